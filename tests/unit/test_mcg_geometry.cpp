// Unit tests of physics/refine_pattern.h, pairing.h and growth.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "growth.h"
#include "tolerances.h"
#include "pairing.h"
#include "refine_pattern.h"
#include "split_spin.h"

using namespace mcg;

namespace {
double norm(const std::array<double, 3> &a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double dist(const std::array<double, 3> &a, const std::array<double, 3> &b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
}  // namespace

namespace {
/* children of a pattern: inside the parent's sphere at birth, never overlapping each other at
   their regular size (neighbours exactly touching, up to the clearance), centre of mass kept */
void check_sibling_free(const RefinePattern &p, double child_radius)
{
  std::array<double, 3> com{0, 0, 0};
  double nearest = 1e300;
  for (int c = 0; c < p.k; ++c) {
    EXPECT_LE(norm(p.pos[c]) + p.start_radius, 1.0 + 1e-12);  // inside the parent's sphere
    for (int d = 0; d < 3; ++d) com[d] += p.pos[c][d] / p.k;
    for (int e = c + 1; e < p.k; ++e) nearest = std::min(nearest, dist(p.pos[c], p.pos[e]));
  }
  EXPECT_GE(nearest, 2.0 * child_radius);                                    // no overlap at full size
  EXPECT_LE(nearest, 2.0 * child_radius * (1.0 + 2.0 * SIBLING_CLEARANCE));  // touching neighbours
  EXPECT_NEAR(norm(com), 0.0, 1e-15);                                        // centre of mass unchanged
  EXPECT_GT(p.start_radius, 0.0);
  EXPECT_LT(p.start_radius, child_radius);
}
}  // namespace

TEST(Refine, CubicPatternIsThePapersSiblingFree)
{
  const RefinePattern p = refine_pattern(2.0, 1.0);
  ASSERT_EQ(p.k, 8);
  EXPECT_DOUBLE_EQ(p.child_factor, 1.0);
  // centres at +-d/2 (d = R the child's regular diameter), start diameter (2 - sqrt 3) d
  for (int c = 0; c < 8; ++c)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(std::fabs(p.pos[c][d]), 0.5, 1e-8);
  EXPECT_NEAR(2.0 * p.start_radius, 2.0 - std::sqrt(3.0), 1e-8);
  check_sibling_free(p, 0.5);
}

TEST(Refine, HalvingLadderAndIntermediates)
{
  // 4 -> 8 x 2 (toward 1); the target is never undershot
  EXPECT_EQ(refine_pattern(4.0, 1.0).k, 8);
  EXPECT_DOUBLE_EQ(refine_pattern(4.0, 1.0).child_factor, 2.0);
  EXPECT_EQ(refine_pattern(4.0, 4.0).k, 0);
  EXPECT_EQ(refine_pattern(1.0, 2.0).k, 0);
  // n = 2 and n = 4 intermediates split into target-factor children, sibling-free
  const double l1 = std::cbrt(2.0), l2 = std::cbrt(4.0);
  for (double l : {l1, l2}) {
    const RefinePattern p = refine_pattern(l, 1.0);
    EXPECT_EQ(p.k, (int)std::round(l * l * l));
    EXPECT_DOUBLE_EQ(p.child_factor, 1.0);
    check_sibling_free(p, 1.0 / l);  // the child's regular radius in units of the parent's
  }
  // 2^(5/3) (n = 32) toward 1: first 8 children of n = 4
  const RefinePattern p = refine_pattern(std::cbrt(32.0), 1.0);
  EXPECT_EQ(p.k, 8);
  EXPECT_NEAR(p.child_factor, std::cbrt(4.0), 1e-12);
  // 3 cannot be reached from 2 (27/8 is no power of two)
  EXPECT_EQ(refine_pattern(3.0 * std::cbrt(2.0), 2.0).k, -1);
  EXPECT_FALSE(reachable(2.0, 3.0));
  EXPECT_TRUE(reachable(6.0, 3.0));
  EXPECT_TRUE(reachable(1.0, 2.0));
  EXPECT_NEAR(bundled_factor(1.0), std::cbrt(2.0), 1e-15);
}

TEST(Refine, TurnedPatternKeepsEverythingAndHasNoPreferredDirection)
{
  // a rotation is orthonormal with determinant +1; the turned pattern stays sibling-free, inside
  // the parent's sphere, centre of mass kept; the same (seed, tag, step) gives the same turn
  double mean[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
  const int n = 20000;
  for (int t = 0; t < n; ++t) {
    const Eigen::Matrix3d m = pattern_rotation(5489, 1000 + t, 77);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double dot = 0;
        for (int k = 0; k < 3; ++k) dot += m(i, k) * m(j, k);
        ASSERT_NEAR(dot, i == j ? 1.0 : 0.0, 1e-14);
      }
    const double det = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
                       m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
    ASSERT_NEAR(det, 1.0, 1e-14);
    for (int i = 0; i < 3; ++i) {  // where the pattern's x axis goes
      mean[i] += m(i, 0) / n;
      sq[i] += m(i, 0) * m(i, 0) / n;
    }
    if (t < 200)
      for (double l : {2.0, std::cbrt(2.0), std::cbrt(4.0)}) {
        RefinePattern p = refine_pattern(l, 1.0);
        rotate_pattern(p, m);
        check_sibling_free(p, 1.0 / l);
      }
  }
  // uniform over the sphere: mean 0, each component's mean square 1/3 (standard error ~0.002)
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean[i], 0.0, 0.02);
    EXPECT_NEAR(sq[i], 1.0 / 3.0, 0.01);
  }
  EXPECT_TRUE(pattern_rotation(1, 2, 3) == pattern_rotation(1, 2, 3));
  EXPECT_TRUE(pattern_rotation(1, 2, 3) != pattern_rotation(1, 3, 3));
  EXPECT_TRUE(pattern_rotation(1, 2, 3) != pattern_rotation(2, 2, 3));
  EXPECT_TRUE(pattern_rotation(1, 2, 3) != pattern_rotation(1, 2, 4));
}

/* the children's angular momentum about the parent's centre (orbital + spin) and kinetic energy
   of their rotation about it, per parent mass, for the common spin wc (pos in units of R) */
static void split_motion(const mcg::RefinePattern &p, double rs, const double wc[3], double L[3], double &ke)
{
  L[0] = L[1] = L[2] = 0.0;
  ke = 0.0;
  for (const auto &d : p.pos) {
    const double v[3] = {wc[1] * d[2] - wc[2] * d[1], wc[2] * d[0] - wc[0] * d[2], wc[0] * d[1] - wc[1] * d[0]};
    const double dxv[3] = {d[1] * v[2] - d[2] * v[1], d[2] * v[0] - d[0] * v[2], d[0] * v[1] - d[1] * v[0]};
    for (int a = 0; a < 3; ++a) L[a] += (dxv[a] + 0.4 * rs * rs * wc[a]) / p.k;
    ke += 0.5 * ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 0.4 * rs * rs * (wc[0] * wc[0] + wc[1] * wc[1] + wc[2] * wc[2])) / p.k;
  }
}

/* Breaks caught: the cap removed (the two-child split about its axis spins 23 x the parent);
   the orbital part left out of J (the angular momentum is not kept) */
TEST(Refine, RigidSpinKeepsAngularMomentumAndNoSurfaceOutrunsTheParent)
{
  // eight children: the cube's inertia is isotropic, J / (m R^2) = (2/3) |d|^2 + 0.4 rs^2 with
  // |d|^2 = 3/4 and rs = (2 - sqrt 3) / 2, so w' = 0.4 w / (1/2 + 0.4 rs^2) = 0.7887 w
  const mcg::RefinePattern p8 = mcg::refine_pattern(2.0, 1.0);
  const double rs8 = (2.0 - std::sqrt(3.0)) / 2.0;
  ASSERT_NEAR(p8.start_radius, rs8, 1e-8);  // the siblings' clearance of 1e-9
  const Eigen::Vector3d w(3.0, -1.0, 2.0);
  const Eigen::Vector3d w8 = mcg::rigid_split_spin(p8, p8.start_radius, w);
  const double expect = 0.4 / (0.5 + 0.4 * rs8 * rs8);
  EXPECT_NEAR(expect, 0.78868, 1e-5);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(w8[a], expect * w[a], 1e-8);
  // each pattern: the angular momentum 0.4 R^2 w kept (uncapped) or its size cut with the spin
  // (capped), the kinetic energy never above the parent's 0.2 R^2 |w|^2, |w'| <= |w|
  for (double l : {2.0, std::cbrt(2.0), std::cbrt(4.0)}) {
    mcg::RefinePattern p = mcg::refine_pattern(l, 1.0);
    for (const Eigen::Vector3d &wi : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0.3, -2, 1)}) {
      const Eigen::Vector3d wc = mcg::rigid_split_spin(p, p.start_radius, wi);
      double L[3], ke;
      const double wa[3] = {wc[0], wc[1], wc[2]};
      split_motion(p, p.start_radius, wa, L, ke);
      EXPECT_LE(wc.norm(), wi.norm() * (1 + 1e-12)) << "k " << p.k;
      EXPECT_LE(ke, 0.2 * wi.squaredNorm() * (1 + 1e-12)) << "k " << p.k;
      const Eigen::Vector3d Lv(L[0], L[1], L[2]);
      if (wc.norm() < wi.norm() * (1 - 1e-9)) {
        EXPECT_NEAR((Lv - 0.4 * wi).norm(), 0.0, 1e-12) << "k " << p.k;
      } else {
        EXPECT_LE(Lv.norm(), 0.4 * wi.norm() * (1 + 1e-12)) << "k " << p.k;
      }
    }
  }
  // two children turned about their own axis: J there is 0.4 rs^2, the cap decides (|w'| = |w|)
  const mcg::RefinePattern p2 = mcg::refine_pattern(std::cbrt(2.0), 1.0);
  EXPECT_NEAR(mcg::rigid_split_spin(p2, p2.start_radius, Eigen::Vector3d(1, 0, 0)).norm(), 1.0, 1e-12);
}

TEST(Pairing, NearestAvailableOncePerPass)
{
  // a row 0, 1, 2.5 (spacing in units of the search radius 1.2): 0-1 pair, 2.5 waits
  std::vector<Candidate> c = {{{0, 0, 0}, 0, 1.2, 10}, {{1, 0, 0}, 0, 1.2, 11}, {{2.5, 0, 0}, 0, 1.2, 12}};
  auto p = pair_nearest(c);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].first, 0);
  EXPECT_EQ(p[0].second, 1);
  // nearest *available*: 1's nearest is 2 at 0.5, but 0 (first by id) took 1 -> 2 pairs with 3
  c = {{{0, 0, 0}, 0, 2, 1}, {{0.9, 0, 0}, 0, 2, 2}, {{1.4, 0, 0}, 0, 2, 3}, {{3.0, 0, 0}, 0, 2, 4}};
  p = pair_nearest(c);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], std::make_pair(0, 1));
  EXPECT_EQ(p[1], std::make_pair(2, 3));
  // different keys (factor level, type) never pair
  c = {{{0, 0, 0}, 0, 2, 1}, {{0.5, 0, 0}, 1, 2, 2}};
  EXPECT_TRUE(pair_nearest(c).empty());
  // a lone entity
  c = {{{0, 0, 0}, 0, 2, 1}};
  EXPECT_TRUE(pair_nearest(c).empty());
}

TEST(Pairing, RandomCloudEachAtMostOnceAndOrderIndependent)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Candidate> c;
  for (int i = 0; i < 500; ++i) c.push_back({{u(rng), u(rng), u(rng)}, i % 3, 1.5, 1000 - i});
  auto p = pair_nearest(c);
  std::vector<int> seen(c.size(), 0);
  for (auto &q : p) {
    ++seen[q.first];
    ++seen[q.second];
    EXPECT_EQ(c[q.first].key, c[q.second].key);
    const double dx = c[q.first].x[0] - c[q.second].x[0], dy = c[q.first].x[1] - c[q.second].x[1],
                 dz = c[q.first].x[2] - c[q.second].x[2];
    EXPECT_LE(std::sqrt(dx * dx + dy * dy + dz * dz), 1.5);
  }
  for (int s : seen) EXPECT_LE(s, 1);
  // the storage order does not matter (ids fix the order)
  std::vector<Candidate> r(c.rbegin(), c.rend());
  auto p2 = pair_nearest(r);
  ASSERT_EQ(p.size(), p2.size());

  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(c[p[k].first].id, r[p2[k].first].id);
    EXPECT_EQ(c[p[k].second].id, r[p2[k].second].id);
  }
}

namespace {
/* the same greedy rule by brute force, with minimum-image distances along periodic axes */
std::vector<std::pair<int, int>> pair_brute(const std::vector<Candidate> &c, const PairBox &box)
{
  std::vector<int> order(c.size());
  for (size_t i = 0; i < c.size(); ++i) order[i] = (int)i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return c[a].id < c[b].id; });
  std::vector<char> taken(c.size(), 0);
  std::vector<std::pair<int, int>> p;
  for (int i : order) {
    if (taken[i]) continue;
    int best = -1;
    double bd = 0;
    for (size_t j = 0; j < c.size(); ++j) {
      if ((int)j == i || taken[j] || c[j].key != c[i].key) continue;
      double d2 = 0;
      for (int d = 0; d < 3; ++d) {
        double v = c[j].x[d] - c[i].x[d];
        if (box.periodic[d]) v -= box.len[d] * std::round(v / box.len[d]);
        d2 += v * v;
      }
      const double s = std::min(c[i].search, c[j].search);
      if (d2 > s * s) continue;
      if (best < 0 || d2 < bd || (d2 == bd && c[j].id < c[best].id)) best = (int)j, bd = d2;
    }
    if (best >= 0) taken[i] = taken[best] = 1, p.push_back({i, best});
  }
  return p;
}
}  // namespace

// the partner whose place a bundled grain takes: the same whichever order the two IDs come
// in, and either partner half of the time, also for the runs of neighbouring IDs a stream
// makes (consecutive tags, tags a fixed step apart)
TEST(Pairing, PlacementDrawIsSymmetricAndFair)
{
  for (long step : {1L, 2L, 7L, 1000L}) {
    int second = 0, n = 0;
    for (long a = 1; a <= 20000; ++a) {
      const long b = a + step;
      const bool s = mcg::place_at_second(a, b);
      EXPECT_EQ(s, !mcg::place_at_second(b, a)) << a << " " << b;
      second += s;
      ++n;
    }
    // binomial(20000, 1/2): standard deviation 71
    EXPECT_NEAR(second, n / 2, 4 * 71) << "step " << step;
  }
}

TEST(Pairing, KeysSeparateFactorsAndTypesKnownOrNot)
{
  const double c2 = std::cbrt(2.0), c4 = std::cbrt(4.0);
  EXPECT_NE(pairing_key(1.0, 1, 2), pairing_key(c2, 1, 2));
  EXPECT_NE(pairing_key(c2, 1, 2), pairing_key(c4, 1, 2));
  EXPECT_NE(pairing_key(c4, 1, 2), pairing_key(2.0, 1, 2));
  EXPECT_NE(pairing_key(2.0, 1, 2), pairing_key(2.0, 2, 2));
  EXPECT_NE(pairing_key(3.0, 1, 2), pairing_key(std::cbrt(32.0), 1, 2));  // off the ladder too
  EXPECT_EQ(pairing_key(c2, 1, 2), pairing_key(1.259921, 1, 2));  // factors carry 6 digits
  EXPECT_EQ(pairing_key(16.0, 60, 60), pairing_key(16.0, 60, 60));
  EXPECT_GT(pairing_key(32.0, 99, 99), 0);
}

TEST(Pairing, PeriodicImagesPairAcrossTheBoundary)
{
  // two entities at either end of a periodic x axis of length 10: 0.6 apart through the
  // boundary, 9.4 without it
  PairBox box;
  box.periodic[0] = true;
  box.lo[0] = 0.0;
  box.len[0] = 10.0;
  std::vector<Candidate> c = {{{0.2, 0, 0}, 0, 1.0, 1}, {{9.6, 0, 0}, 0, 1.0, 2}};
  EXPECT_TRUE(pair_nearest(c).empty());
  ASSERT_EQ(pair_nearest(c, box).size(), 1u);
  // a random cloud in a box periodic in x and y (periods 3 and 7 cells of the search radius,
  // and a period shorter than three cells): the grid gives the brute-force result
  for (double lx : {3.0, 7.5, 2.0}) {
    PairBox b;
    b.periodic[0] = b.periodic[1] = true;
    b.len[0] = lx;
    b.len[1] = 7.0;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Candidate> r;
    for (int i = 0; i < 400; ++i) r.push_back({{u(rng) * lx, u(rng) * 7.0, u(rng) * 4.0}, i % 2, 0.9 + 0.2 * u(rng), 5000 - 3 * i});
    EXPECT_EQ(pair_nearest(r, b), pair_brute(r, b)) << "period " << lx;
    EXPECT_EQ(pair_nearest(r), pair_brute(r, PairBox())) << "no periodic axis";
  }
}

TEST(Growth, ThresholdBoundsOverlapAndNeverShrinks)
{
  const double thr = 0.015;
  // free space: straight to the regular radius
  GrowthLimit free(0.7, 1.0, thr);
  free.neighbour(10.0, 1.0, false);
  EXPECT_DOUBLE_EQ(free.radius(), 1.0);
  // a fixed neighbour at contact: at most threshold * current diameter of overlap
  GrowthLimit g(0.7, 1.0, thr);
  g.neighbour(1.7, 1.0, false);
  EXPECT_NEAR(g.radius() + 1.0 - 1.7, thr * 2 * 0.7, 1e-12);
  // two growing neighbours share the allowance: together within the threshold
  GrowthLimit a(0.7, 1.0, thr), b(0.7, 1.0, thr);
  a.neighbour(1.4, 0.7, true);
  b.neighbour(1.4, 0.7, true);
  EXPECT_LE(a.radius() + b.radius() - 1.4, thr * 2 * 0.7 + 1e-12);
  // a wall at distance h
  GrowthLimit w(0.7, 1.0, thr);
  w.wall(0.8);
  EXPECT_NEAR(w.radius() - 0.8, thr * 1.4, 1e-12);
  // already overlapping more than the threshold: no growth, no shrinking
  GrowthLimit o(0.7, 1.0, thr);
  o.neighbour(1.5, 1.0, false);
  EXPECT_DOUBLE_EQ(o.radius(), 0.7);
  EXPECT_NEAR(o.max_overlap(), 0.2, 1e-12);
  // the skin budget caps the jump
  GrowthLimit c(0.7, 1.0, thr);
  c.cap(0.05);
  EXPECT_DOUBLE_EQ(c.radius(), 0.75);
}

TEST(Growth, RelaxJumpsInFreeSpaceThenGrowsAtItsRate)
{
  const double thr = 0.015, rate_step = 0.001;
  // nothing in reach at full size: the jump, as the paper
  GrowthLimit free(0.3, 1.0, thr, rate_step);
  free.neighbour(2.5, 1.0, false);
  free.wall(1.2);
  EXPECT_DOUBLE_EQ(free.radius(), 1.0);
  // a fixed neighbour 0.5 away from contact: free up to contact, then one rate step
  GrowthLimit g(0.3, 1.0, thr, rate_step);
  g.neighbour(1.8, 1.0, false);
  EXPECT_NEAR(g.radius(), 0.8 + rate_step, 1e-15);
  // already overlapping: one rate step at most, whatever the allowance left
  GrowthLimit o(0.8, 1.0, thr, rate_step);
  o.neighbour(1.79, 1.0, false);
  EXPECT_NEAR(o.radius(), 0.8 + rate_step, 1e-15);
  // the threshold stays a cap
  GrowthLimit c(0.8, 1.0, thr, 1.0);
  c.neighbour(1.8, 1.0, false);
  EXPECT_NEAR(c.radius() + 1.0 - 1.8, thr * 1.6, 1e-12);
  // two growing neighbours: half the gap each before the rate applies
  GrowthLimit a(0.5, 1.0, thr, rate_step);
  a.neighbour(1.4, 0.5, true);
  EXPECT_NEAR(a.radius(), 0.7 + rate_step, 1e-15);
  // the threshold rule (rate < 0) re-inflates to the cap
  GrowthLimit t(0.8, 1.0, thr);
  t.neighbour(1.8, 1.0, false);
  EXPECT_NEAR(t.radius() + 1.0 - 1.8, thr * 1.6, 1e-12);
}

TEST(Growth, RelaxRateIsAFractionOfTheDiameterPerCollisionTime)
{
  EXPECT_DOUBLE_EQ(relax_rate(0.01, 0.5e-3, 1e-6, 1e-4), 0.01 * 1e-3 * 1e-2);
  EXPECT_DOUBLE_EQ(relax_rate(0.01, 0.5e-3, 1e-6, 0.0), 0.0);
}

TEST(Growth, WorkIsTheElasticEnergyAddedAndSpinKeepsAngularMomentum)
{
  // contact from 0 to 1e-6 overlap with k = 1000: 0.5 k d^2
  EXPECT_NEAR(growth_work(1000.0, 0.5e-3, 0.5e-3 + 1e-6, 0.5e-3, 1e-3), 0.5 * 1000.0 * 1e-12, 1e-9 * 5e-10);
  // from 1e-6 to 2e-6: 0.5 k (4 - 1) 1e-12
  EXPECT_NEAR(growth_work(1000.0, 0.5e-3 + 1e-6, 0.5e-3 + 2e-6, 0.5e-3, 1e-3), 1.5e-9, 1e-9 * 1.5e-9);
  // no contact before or after: nothing
  EXPECT_DOUBLE_EQ(growth_work(1000.0, 0.3e-3, 0.4e-3, 0.5e-3, 1e-3), 0.0);
  // I omega = 0.4 m r^2 omega kept when r doubles
  const double r = 0.2, r2 = 0.4, w = 100.0;
  EXPECT_NEAR(0.4 * r2 * r2 * (w * spin_scale(r, r2)), 0.4 * r * r * w, 1e-14);
}


TEST(Growth, NearListLeavesOutOnlyNeighboursBeyondEveryLaterReach)
{
  // a neighbour left out of the near list (centre distance >= near_reach when the list is
  // taken) must stay beyond the look's reach while both have moved by less than slack/2 and
  // radii have grown in any allowed way: j up to its regular radius, a growing j possibly
  // stopping; i up to its regular radius
  std::mt19937 rng(20261219);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double shrunk = 1.0 - GROWN_TOL;
  int worst_case_touches = 0;  // of the cases below where it can
  for (int n = 0; n < 200000; ++n) {
    const double r_reg = 0.5 + 1.5 * u(rng), r = r_reg * (0.2 + 0.8 * u(rng));
    const double r_reg_j = 0.5 + 3.5 * u(rng);
    const bool growing_j = u(rng) < 0.5;
    const double rj = growing_j ? r_reg_j * (0.2 + (shrunk - 0.2) * u(rng)) : r_reg_j * (shrunk + (1.0 - shrunk) * u(rng));
    const double slack = n % 10 == 0 ? 0.0 : u(rng);
    const double d0 = near_reach(r, r_reg, rj, r_reg_j, growing_j, slack) * (1.0 + (n % 3 == 0 ? 0.0 : 0.1 * u(rng)));
    // how much looser than the look's reach the list is: the slack and j's growth to come
    EXPECT_NEAR(near_reach(r, r_reg, rj, r_reg_j, growing_j, slack) - look_reach(r, r_reg, rj, growing_j),
                slack + std::max(0.0, r_reg_j - rj), 1e-12);
    // later: the worst approach (head on, each by just under slack/2) and some growth
    const double d1 = d0 - slack * (1.0 - 1e-9);
    const double r1 = n % 4 == 0 ? r_reg : r + (r_reg - r) * u(rng);
    const double rj1 = n % 5 == 0 ? std::max(rj, r_reg_j) : rj + (std::max(rj, r_reg_j) - rj) * u(rng);
    const bool growing_j1 = growing_j && rj1 < r_reg_j * shrunk;
    ASSERT_GE(d1, look_reach(r1, r_reg, rj1, growing_j1) - 1e-12 * d0)
        << "r " << r << " r_reg " << r_reg << " rj " << rj << " r_reg_j " << r_reg_j << " growing " << growing_j;
    // the bound is tight: a growing j at the list's distance that grows to just below its
    // regular radius while i does not grow comes into reach after a head-on approach of a
    // little more than the slack
    if (growing_j && slack > 0.1) {
      const double rj_end = r_reg_j * shrunk * (1.0 - 1e-12);
      const double d_end = near_reach(r, r_reg, rj, r_reg_j, true, slack) - slack * (1.0 + 1e-6);
      if (d_end < look_reach(r, r_reg, rj_end, rj_end < r_reg_j * shrunk)) ++worst_case_touches;
    }
  }
  EXPECT_GT(worst_case_touches, 40000);
}

TEST(Growth, FreeRuleNeverCreatesOverlap)
{
  // the free rule is the relax limit with no allowance and no rate: up to contact, no further
  GrowthLimit g(0.3, 1.0, 0.0, 0.0);
  g.neighbour(1.8, 1.0, false);
  g.wall(0.9);
  EXPECT_DOUBLE_EQ(g.radius(), 0.8);
  GrowthLimit o(0.8, 1.0, 0.0, 0.0);  // already touching: stays
  o.neighbour(1.79, 1.0, false);
  EXPECT_DOUBLE_EQ(o.radius(), 0.8);
  GrowthLimit f(0.3, 1.0, 0.0, 0.0);  // nothing in reach: full size
  f.neighbour(3.0, 1.0, false);
  EXPECT_DOUBLE_EQ(f.radius(), 1.0);
}

TEST(Growth, HeldByOneNeighbourStaysAtItsRadiusWhateverElseItSees)
{
  // a look may stop at the neighbour that held the grower at its last look: when that one
  // alone holds it (held()), the whole look gives the same radius, bit for bit, under every
  // rule and with any further neighbours, walls and caps, growing or not
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int held_cases = 0, grew_cases = 0;
  for (int n = 0; n < 100000; ++n) {
    const double r_reg = 0.5 + u(rng), r = r_reg * (0.3 + 0.69 * u(rng));
    const double thr = n % 3 == 0 ? 0.0 : (n % 3 == 1 ? 0.001 : 0.015);
    const double rate = n % 4 == 0 ? -1.0 : 1e-4 * u(rng);  // < 0: the threshold rule
    const double allow = thr * 2.0 * r;
    // the holding neighbour: overlapping by about the allowance (either side of it)
    const double rj = 0.4 + 1.2 * u(rng);
    const bool growing = u(rng) < 0.5;
    const double dist = r + rj - allow * (0.9 + 0.2 * u(rng)) - (thr == 0.0 ? 1e-3 * u(rng) : 0.0);
    GrowthLimit one(r, r_reg, thr, rate);
    one.neighbour(dist, rj, growing);
    GrowthLimit all(r, r_reg, thr, rate);
    const int before = n % 5, after = (n / 5) % 5;
    auto others = [&](GrowthLimit &g, int k) {
      for (int q = 0; q < k; ++q) g.neighbour(0.5 * (r + rj) + 3.0 * u(rng), 0.3 + u(rng), u(rng) < 0.5);
    };
    others(all, before);
    all.neighbour(dist, rj, growing);
    others(all, after);
    if (n % 7 == 0) all.wall(r * (0.5 + u(rng)));
    if (n % 2 == 0) all.cap(0.1 * r * u(rng));
    if (one.held()) {
      ++held_cases;
      EXPECT_TRUE(all.held());
      ASSERT_EQ(all.radius(), r) << "n " << n;
      EXPECT_LE(one.bound_of(dist, rj, growing), r);
    } else if (all.radius() > r) {
      ++grew_cases;
    }
  }
  EXPECT_GT(held_cases, 20000);
  EXPECT_GT(grew_cases, 10000);
}

TEST(Growth, PickIsTheBranchFreeSelect)
{
  EXPECT_EQ(pick(true, 1.25, -3.5), 1.25);
  EXPECT_EQ(pick(false, 1.25, -3.5), -3.5);
  EXPECT_TRUE(std::signbit(pick(true, -0.0, 0.0)));
  EXPECT_FALSE(std::signbit(pick(false, -0.0, 0.0)));
  EXPECT_TRUE(std::isinf(pick(false, 0.0, HUGE_VAL)));
}
