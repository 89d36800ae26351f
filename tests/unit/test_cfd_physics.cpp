// Unit tests of the DEM-CFD physics headers: drag.h (Gidaspow, CG scaling) and voidfraction.h.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "drag.h"
#include "voidfraction.h"

namespace D = mcg::drag;
namespace VF = mcg::voidfraction;

static const double RHO = 1.2, MU = 1.8e-5;

TEST(Drag, SchillerNaumannAndCap)
{
  EXPECT_NEAR(D::cd(1.0), 24.0 * 1.15, 1e-12);
  EXPECT_NEAR(D::cd(100.0), 0.24 * (1.0 + 0.15 * std::pow(100.0, 0.687)), 1e-12);
  EXPECT_DOUBLE_EQ(D::cd(1000.1), 0.44);
  EXPECT_DOUBLE_EQ(D::cd(5e4), 0.44);
}

TEST(Drag, ErgunBranchGivesErgunPressureDrop)
{
  // a fixed bed: per unit volume the drag is beta u_i, and -eps dp/dz = beta u_i, u_i = U / eps
  for (double eps : {0.36, 0.45, 0.6, 0.8}) {
    for (double U : {0.01, 0.2, 1.5}) {
      const double d = 1e-3, ui = U / eps;
      const double beta = D::gidaspow_beta(eps, RHO, MU, d, ui);
      EXPECT_NEAR(beta * ui / eps, D::ergun_pressure_gradient(eps, RHO, MU, d, U),
                  1e-10 * D::ergun_pressure_gradient(eps, RHO, MU, d, U));
    }
  }
}

TEST(Drag, WenYuBranchAboveEightTenths)
{
  const double eps = 0.9, d = 2e-3, u = 0.7;
  const double re = eps * RHO * d * u / MU;
  const double expect = 0.75 * D::cd(re) * eps * (1 - eps) * RHO * u / d * std::pow(eps, -2.65);
  EXPECT_NEAR(D::gidaspow_beta(eps, RHO, MU, d, u), expect, 1e-12 * expect);
  EXPECT_NEAR(D::gidaspow_beta(0.8, RHO, MU, d, u), D::ergun_beta(0.8, RHO, MU, d, u), 1e-12);
}

TEST(Drag, SingleSphereLimits)
{
  // eps -> 1: F = Cd pi/8 d^2 rho u^2; in the Stokes regime 3 pi mu d u
  const double d = 1e-4, u = 1e-4, V = VF::sphere_volume(d);
  const double K = D::grain_drag_coefficient(V, 1.0, RHO, MU, d, u);
  const double re = RHO * d * u / MU;
  EXPECT_NEAR(K * u, D::cd(re) * M_PI / 8 * d * d * RHO * u * u, 1e-12 * K * u);
  EXPECT_NEAR(K * u / (3 * M_PI * MU * d * u), 1.0, 2e-3);
  // continuous as the solid fraction vanishes
  const double K2 = D::grain_drag_coefficient(V, 1.0 - 1e-12, RHO, MU, d, u);
  EXPECT_NEAR(K2 / K, 1.0, 1e-8);
}

TEST(Drag, VolumeBasedCgScaling)
{
  // a grain of factor l: beta with d_p, force l^3 times the primary particle's
  const double dp = 1e-3, Vp = VF::sphere_volume(dp);
  for (double l : {std::cbrt(2.0), 2.0, 4.0, 6.0}) {
    for (double eps : {0.45, 0.95}) {
      const double Kp = D::grain_drag_coefficient(Vp, eps, RHO, MU, dp, 0.3);
      const double Kg = D::grain_drag_coefficient(l * l * l * Vp, eps, RHO, MU, dp, 0.3);
      EXPECT_NEAR(Kg, l * l * l * Kp, 1e-12 * Kg);
    }
  }
}

TEST(Drag, TerminalVelocityBalancesWeight)
{
  const double rp = 2500, g = 9.81;
  for (double d : {5e-5, 5e-4, 2e-3}) {
    const double ut = D::terminal_velocity(rp, d, RHO, MU, g);
    const double V = VF::sphere_volume(d);
    const double K = D::grain_drag_coefficient(V, 1.0, RHO, MU, d, ut);
    EXPECT_NEAR(K * ut, (rp - RHO) * V * g, 1e-9 * rp * V * g);
  }
  // Stokes: (rho_p - rho) g d^2 / (18 mu) for a small particle
  const double d = 1e-6, ut = D::terminal_velocity(rp, d, RHO, MU, g);  // Re ~ 5e-5
  EXPECT_NEAR(ut / ((rp - RHO) * g * d * d / (18 * MU)), 1.0, 1e-3);
}

TEST(VoidFraction, CubeHasTheSphereVolume)
{
  for (double d : {1e-4, 2e-3}) {
    const double a = VF::cube_edge(d);
    EXPECT_NEAR(a * a * a, VF::sphere_volume(d), 1e-15 * VF::sphere_volume(d) + 1e-30);
  }
}

TEST(VoidFraction, CubeSharesSumToItsVolumeOverAGrid)
{
  // boxes of a 4 x 4 x 4 grid of 1 mm cells (a partition): the cube's shares sum to a^3
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5e-3, 3.5e-3);
  for (int trial = 0; trial < 200; ++trial) {
    const double c[3] = {u(rng), u(rng), u(rng)};
    const double a = VF::cube_edge(0.9e-3);
    double sum = 0.0;
    int touched = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) {
          const double lo[3] = {i * 1e-3, j * 1e-3, k * 1e-3}, hi[3] = {(i + 1) * 1e-3, (j + 1) * 1e-3, (k + 1) * 1e-3};
          const double v = VF::cube_in_box(c, a, lo, hi);
          sum += v;
          touched += v > 0;
        }
    EXPECT_NEAR(sum, a * a * a, 1e-12 * a * a * a);
    EXPECT_LE(touched, 8);  // a cube smaller than the cells touches at most the corners' cells
  }
}

TEST(VoidFraction, DividedPartsLieInTheirShells)
{
  const auto pts = VF::divided_offsets(14);
  ASSERT_EQ(pts.size(), 29u);
  EXPECT_DOUBLE_EQ(std::sqrt(pts[0][0] * pts[0][0] + pts[0][1] * pts[0][1] + pts[0][2] * pts[0][2]), 0.0);
  for (size_t k = 1; k < pts.size(); ++k) {
    const double r = std::sqrt(pts[k][0] * pts[k][0] + pts[k][1] * pts[k][1] + pts[k][2] * pts[k][2]);
    const int shell = k <= 14 ? 0 : 1;
    const double r0 = std::cbrt((1.0 + 14 * shell) / 29.0), r1 = std::cbrt((1.0 + 14 * (shell + 1)) / 29.0);
    EXPECT_GT(r, r0);
    EXPECT_LT(r, r1);
  }
  // the centroid of the points is near the centre (no bias of the void fraction)
  double m[3] = {0, 0, 0};
  for (const auto &p : pts)
    for (int d = 0; d < 3; ++d) m[d] += p[d] / pts.size();
  EXPECT_LT(std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]), 0.1);
}

// Di Felice (1994), the CFDEM form: a second drag law, against its formula written out here
TEST(Drag, DiFeliceAgainstItsFormula)
{
  const double rho = 1.2, mu = 1.8e-5, d = 1e-3;
  for (double eps : {0.4, 0.6, 0.85, 1.0})
    for (double u : {0.01, 0.1, 1.0, 10.0}) {
      const double re = eps * rho * d * u / mu;
      const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2.0);
      const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2.0) / 2.0);
      const double F = 0.5 * cd * rho * (M_PI * d * d / 4.0) * eps * eps * u * u * std::pow(eps, -chi);
      EXPECT_NEAR(D::difelice_sphere_K(eps, rho, mu, d, u) * u, F, 1e-12 * F) << eps << " " << u;
    }
  // one value by hand: eps 0.6, |u - v| = 1 m/s, Re = 40: Cd 1.92918, chi 3.05338
  EXPECT_NEAR(D::difelice_sphere_K(0.6, rho, mu, d, 1.0), 1.55706e-6, 1e-4 * 1.55706e-6);
  EXPECT_NEAR(D::difelice_chi(std::pow(10.0, 1.5)), 3.05, 1e-12);  // the dip of chi at Re = 10^1.5
}

TEST(Drag, DiFeliceLimitsAndScaling)
{
  const double rho = 1000.0, mu = 1e-3, d = 5e-4;
  // creeping flow: K stays finite and continuous as |u - v| -> 0: 23.04 / 24 of Stokes
  const double K0 = D::difelice_sphere_K(1.0, rho, mu, d, 0.0);
  EXPECT_NEAR(K0, 23.04 / 24.0 * 3.0 * M_PI * mu * d, 1e-12 * K0);
  EXPECT_NEAR(D::difelice_sphere_K(1.0, rho, mu, d, 1e-9), K0, 1e-3 * K0);
  // volume-based CG: a grain of 8 primaries' volume gets 8 primaries' drag
  const double Vp = M_PI / 6.0 * d * d * d;
  for (double eps : {0.45, 0.9})
    EXPECT_NEAR(D::difelice_grain_K(8.0 * Vp, eps, rho, mu, d, 0.05), 8.0 * D::difelice_sphere_K(eps, rho, mu, d, 0.05),
                1e-12 * D::difelice_grain_K(8.0 * Vp, eps, rho, mu, d, 0.05));
  // denser suspensions drag harder (eps^(2 - chi), chi > 2)
  EXPECT_GT(D::difelice_sphere_K(0.5, rho, mu, d, 0.05), D::difelice_sphere_K(0.9, rho, mu, d, 0.05));
}
