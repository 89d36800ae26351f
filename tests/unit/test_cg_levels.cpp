// Unit tests of physics/cg_levels.h.
#include <gtest/gtest.h>

#include <cmath>

#include "cg_levels.h"

using mcg::LevelSet;

TEST(Levels, SnapWithinToleranceOnly)
{
  LevelSet s(1e-6);
  EXPECT_EQ(s.insert(2.0), 0);
  EXPECT_EQ(s.insert(2.0 * (1 + 1e-8)), 0);
  EXPECT_EQ(s.insert(2.0 * (1 + 1e-4)), 1);
  EXPECT_EQ(s.find(3.0), -1);
  EXPECT_EQ(s.size(), 2);
}

TEST(Levels, BatchOrderIsRankIndependent)
{
  LevelSet a, b;
  a.insert_batch({4.0, 1.0, 2.0, 1.0});
  b.insert_batch({2.0, 4.0, 1.0});
  ASSERT_EQ(a.size(), 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.factor(i), b.factor(i));
  EXPECT_EQ(a.insert_batch({2.0, 8.0}), 1);
}

TEST(Levels, RepresentedCountIsExactIntegerOnTheBundlingLadder)
{
  // 1 -> 2^(1/3) -> 2^(2/3) -> 2 -> ... -> 16: n = l^3 doubles each step
  double l = 1.0, n = 1.0;
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(LevelSet::represented_by(l), n) << "l = " << l;
    l = std::cbrt(2.0 * l * l * l);
    n *= 2.0;
  }
  EXPECT_EQ(LevelSet::represented_by(6.0), 216.0);
  EXPECT_EQ(LevelSet::represented_by(3.0), 27.0);
}
