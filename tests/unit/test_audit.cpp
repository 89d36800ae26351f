// physics/audit.h against closed forms of two-body mechanics
#include <gtest/gtest.h>

#include <cmath>

#include "audit.h"

namespace {

// a perfectly inelastic merge of two spheres into one at their centre of mass: momentum kept,
// the translational energy of the relative motion (mu v_rel^2 / 2) lost, and the orbital
// angular momentum of the pair about its centre (mu r x v_rel) removed
const double ZERO[3] = {0.0, 0.0, 0.0};

// two partners a and b (no spin) merged into one grain of their mass and momentum placed at
// `at` (their centre of mass when null); c: their centre of mass
mcg::Change merge(double ma, double mb, const double xa[3], const double xb[3], const double va[3],
                  const double vb[3], const double *at, double c[3])
{
  const double m = ma + mb;
  double v[3];
  for (int d = 0; d < 3; ++d) {
    c[d] = (ma * xa[d] + mb * xb[d]) / m;
    v[d] = (ma * va[d] + mb * vb[d]) / m;
  }
  mcg::Change e;
  e.add(-1.0, ma, xa, va, ZERO, 0.1, c);
  e.add(-1.0, mb, xb, vb, ZERO, 0.1, c);
  e.add(1.0, m, at ? at : c, v, ZERO, 0.2, c);
  return e;
}

TEST(Audit, InelasticMergeAtCentreOfMass)
{
  const double ma = 2.0, mb = 3.0, m = ma + mb, mu = ma * mb / m;
  const double xa[3] = {0.0, 0.0, 0.0}, xb[3] = {1.0, 0.0, 0.0};
  const double va[3] = {0.5, 1.0, 0.0}, vb[3] = {-0.5, -2.0, 0.0};
  double c[3];
  const mcg::Change e = merge(ma, mb, xa, xb, va, vb, nullptr, c);
  const double vrel[3] = {va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]};
  const double r[3] = {xa[0] - xb[0], xa[1] - xb[1], xa[2] - xb[2]};
  EXPECT_NEAR(e.mass, 0.0, 1e-15);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(e.momentum[d], 0.0, 1e-15);
  EXPECT_NEAR(e.ke_trans, -0.5 * mu * (vrel[0] * vrel[0] + vrel[1] * vrel[1] + vrel[2] * vrel[2]), 1e-14);
  // L_pair about c = mu r x v_rel (z component for vectors in the x-y plane)
  EXPECT_NEAR(e.orbital[2], -mu * (r[0] * vrel[1] - r[1] * vrel[0]), 1e-14);
  EXPECT_NEAR(e.orbital[0], 0.0, 1e-15);
  EXPECT_NEAR(e.ke_rot, 0.0, 0.0);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(e.moment[d], 0.0, 1e-15);  // the centre of mass stays
}

// the same pair merged at a's place (a coarsening's placement): the centre of mass moves by
// mb (xa - xb) / m, so sum m x changes by mb (xa - xb); momentum is kept as before
TEST(Audit, MergeAtOnePartnersPlaceMovesTheCentreOfMass)
{
  const double ma = 2.0, mb = 3.0;
  const double xa[3] = {0.0, 0.5, -1.0}, xb[3] = {1.0, 0.0, 2.0};
  const double va[3] = {0.5, 1.0, 0.0}, vb[3] = {-0.5, -2.0, 0.0};
  double c[3];
  const mcg::Change e = merge(ma, mb, xa, xb, va, vb, xa, c);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(e.moment[d], mb * (xa[d] - xb[d]), 1e-14);
    EXPECT_NEAR(e.momentum[d], 0.0, 1e-15);
  }
}

// a sphere split into two halves that keep its velocity and spin rate, at +-a along x: no
// change of momentum or translational energy; each half's I is (2/5)(m/2) r_c^2
TEST(Audit, SplitKeepsMomentum)
{
  const double m = 4.0, R = 1.0, rc = 0.7, a = 0.5;
  const double x[3] = {1.0, 2.0, 3.0}, v[3] = {0.3, -0.2, 0.1}, w[3] = {0.0, 0.0, 5.0};
  mcg::Change e;
  e.add(-1.0, m, x, v, w, R, x);
  for (int s = -1; s <= 1; s += 2) {
    const double xc[3] = {x[0] + s * a, x[1], x[2]};
    e.add(1.0, 0.5 * m, xc, v, w, rc, x);
  }
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(e.momentum[d], 0.0, 1e-15);
  EXPECT_NEAR(e.ke_trans, 0.0, 1e-15);
  // orbital: sum (m/2)(+-a e_x) x v cancels
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(e.orbital[d], 0.0, 1e-15);
  EXPECT_NEAR(e.spin[2], 0.4 * m * (rc * rc - R * R) * 5.0, 1e-14);
  EXPECT_NEAR(e.ke_rot, 0.5 * 0.4 * m * (rc * rc - R * R) * 25.0, 1e-13);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(e.moment[d], 0.0, 1e-15);
}

TEST(Audit, PackRoundTrip)
{
  mcg::Change e, f;
  const double x[3] = {1, 2, 3}, v[3] = {4, 5, 6}, w[3] = {7, 8, 9}, c[3] = {0, 0, 0};
  e.add(1.0, 2.0, x, v, w, 0.5, c);
  e.events = 3;
  double b[mcg::Change::COUNT];
  e.pack(b);
  f.unpack(b);
  EXPECT_EQ(f.events, 3);
  EXPECT_EQ(f.ke_rot, e.ke_rot);
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(f.orbital[d], e.orbital[d]);
    EXPECT_EQ(f.moment[d], e.moment[d]);
  }
}

}  // namespace
