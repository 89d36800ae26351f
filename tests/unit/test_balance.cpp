// Unit tests of physics/balance.h: the cut planes of fix mcg/balance.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "balance.h"

using namespace mcg;

namespace {
std::vector<double> uniform_cuts(int P)
{
  std::vector<double> c(P + 1);
  for (int i = 0; i <= P; ++i) c[i] = double(i) / P;
  return c;
}
// a bed: all the cost in the lowest `frac` of the axis, evenly
std::vector<double> bed(int nb, double frac)
{
  std::vector<double> h(nb, 0.0);
  for (int b = 0; b < nb; ++b)
    if ((b + 0.5) / nb < frac) h[b] = 1.0;
  return h;
}
}  // namespace

TEST(Balance, ImbalanceIsMaxOverMean)
{
  EXPECT_DOUBLE_EQ(imbalance({1, 1, 1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(imbalance({3, 1}), 1.5);
  EXPECT_DOUBLE_EQ(imbalance({4, 0}), 2.0);
  EXPECT_DOUBLE_EQ(imbalance({0, 0}), 1.0);  // nothing to balance
}

TEST(Balance, UniformCostKeepsUniformCuts)
{
  const std::vector<double> h(400, 2.5), old = uniform_cuts(4);
  const std::vector<double> c = shift_cuts(h, old, 0.01);
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(c[i], old[i], 1e-12);
}

TEST(Balance, TwoRanksSplitABedAtItsMiddle)
{
  const std::vector<double> h = bed(1000, 0.3);
  const std::vector<double> old = uniform_cuts(2);
  EXPECT_DOUBLE_EQ(imbalance(slab_costs(h, old)), 2.0);  // one rank holds the whole bed
  const std::vector<double> c = shift_cuts(h, old, 0.01);
  EXPECT_NEAR(c[1], 0.15, 1e-9);
  EXPECT_NEAR(imbalance(slab_costs(h, c)), 1.0, 1e-9);
}

TEST(Balance, ACutMovesAtMostToItsNeighboursOldPlaceAndRepeatedCallsConverge)
{
  const int P = 4;
  const std::vector<double> h = bed(2000, 0.1);
  std::vector<double> c = uniform_cuts(P);
  const double before = imbalance(slab_costs(h, c));
  EXPECT_DOUBLE_EQ(before, 4.0);
  int calls = 0;
  while (imbalance(slab_costs(h, c)) > 1.01 && calls < 20) {
    const std::vector<double> old = c;
    c = shift_cuts(h, old, 1e-3);
    for (int i = 1; i < P; ++i) {
      EXPECT_GE(c[i], old[i - 1] - 1e-15);
      EXPECT_LE(c[i], old[i + 1] + 1e-15);
    }
    ++calls;
  }
  EXPECT_GT(calls, 1);  // one call could not reach it: cut 3 may not pass cut 2's old place
  EXPECT_LE(imbalance(slab_costs(h, c)), 1.01);
  for (int i = 1; i < P; ++i) EXPECT_NEAR(c[i], 0.1 * i / P, 1e-3);
}

TEST(Balance, RandomCostsKeepOrderWindowAndMinimumWidth)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int P = 2 + trial % 7, nb = 50 + trial;
    const double w = 0.5 / (P * 4.0);
    std::vector<double> h(nb);
    for (double &x : h) x = u(rng) < 0.3 ? 0.0 : u(rng) * u(rng) * 10;
    std::vector<double> c = uniform_cuts(P);
    for (int call = 0; call < 5; ++call) {
      const std::vector<double> old = c;
      c = shift_cuts(h, old, w);
      ASSERT_EQ(c.front(), 0.0);
      ASSERT_EQ(c.back(), 1.0);
      for (int i = 1; i <= P; ++i) ASSERT_GE(c[i] - c[i - 1], w - 1e-12);
      for (int i = 1; i < P; ++i) {
        ASSERT_GE(c[i], old[i - 1] - 1e-12);
        ASSERT_LE(c[i], old[i + 1] + 1e-12);
      }
    }
    // the slab costs add up to the total
    double tot = 0, sum = 0;
    for (double x : h) tot += x;
    for (double x : slab_costs(h, c)) sum += x;
    ASSERT_NEAR(sum, tot, 1e-9 * (1 + tot));
  }
}
