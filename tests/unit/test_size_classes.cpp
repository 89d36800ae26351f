// physics/size_classes.h against the brute-force pair search: the same pairs, none twice
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "size_classes.h"

namespace {

struct Spheres {
  std::vector<double> xyz, r;
  std::vector<const double *> x;
  void add(double a, double b, double c, double rad)
  {
    xyz.push_back(a);
    xyz.push_back(b);
    xyz.push_back(c);
    r.push_back(rad);
  }
  const double *const *pointers()
  {
    x.clear();
    for (std::size_t i = 0; i < r.size(); ++i) x.push_back(&xyz[3 * i]);
    return x.data();
  }
  int n() const { return static_cast<int>(r.size()); }
};

using Pairs = std::set<std::pair<int, int>>;

Pairs brute(const Spheres &s, double f, double skin)
{
  Pairs p;
  for (int i = 0; i < s.n(); ++i)
    for (int j = i + 1; j < s.n(); ++j) {
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d) d2 += (s.xyz[3 * i + d] - s.xyz[3 * j + d]) * (s.xyz[3 * i + d] - s.xyz[3 * j + d]);
      const double c = (s.r[i] + s.r[j]) * f + skin;
      if (d2 <= c * c) p.insert({i, j});
    }
  return p;
}

// the grid's candidates, with the caller's pair test; a pair seen twice fails
Pairs gridded(Spheres &s, double f, double skin, mcg::SizeClassGrid &g, long *candidates = nullptr)
{
  g.build(s.n(), s.pointers(), s.r.data(), f, skin);
  Pairs p;
  long seen = 0;
  for (int i = 0; i < s.n(); ++i)
    g.candidates(i, &s.xyz[3 * i], s.r[i], [&](int j) {
      ++seen;
      EXPECT_GT(j, i);
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d) d2 += (s.xyz[3 * i + d] - s.xyz[3 * j + d]) * (s.xyz[3 * i + d] - s.xyz[3 * j + d]);
      const double c = (s.r[i] + s.r[j]) * f + skin;
      if (d2 <= c * c) {
        EXPECT_TRUE(p.insert({i, j}).second) << "pair " << i << " " << j << " twice";
      }
    });
  if (candidates) *candidates = seen;
  return p;
}

// an MCG-like bed: factors 8, 8/cbrt2, 8/cbrt4, 4, ..., 2 in layers, loosely packed, shuffled
Spheres layered_bed(unsigned seed, int n)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Spheres s;
  for (int i = 0; i < n; ++i) {
    const double z = u(rng);
    const double level = 2.0 * std::pow(2.0, std::floor(6.0 * z) / 3.0);  // 2 .. 2 * 2^(5/3)
    s.add(20.0 * u(rng), 20.0 * u(rng), 60.0 * z, 0.5 * level);
  }
  return s;
}

TEST(SizeClasses, SamePairsAsBruteForceInALayeredBed)
{
  for (unsigned seed : {1u, 2u, 3u}) {
    Spheres s = layered_bed(seed, 3000);
    mcg::SizeClassGrid g;
    const Pairs want = brute(s, 1.0, 0.6);
    const Pairs got = gridded(s, 1.0, 0.6, g);
    EXPECT_GE(g.classes(), 2);
    EXPECT_GT(want.size(), 1000u);
    EXPECT_EQ(got, want) << "seed " << seed;
  }
}

TEST(SizeClasses, ContactDistanceFactorAndZeroSkin)
{
  Spheres s = layered_bed(7, 2000);
  mcg::SizeClassGrid g;
  EXPECT_EQ(gridded(s, 1.2, 0.0, g), brute(s, 1.2, 0.0));
}

// radii over four decades, one class each at most 8: the last class takes all that is finer
TEST(SizeClasses, WideSpreadAndClassLimit)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Spheres s;
  for (int i = 0; i < 2500; ++i) s.add(30.0 * u(rng), 30.0 * u(rng), 30.0 * u(rng), std::pow(10.0, -3.0 * u(rng)) * 2.0);
  mcg::SizeClassGrid g(2.0, 4);
  EXPECT_EQ(gridded(s, 1.0, 0.05, g), brute(s, 1.0, 0.05));
  EXPECT_EQ(g.classes(), 4);
  for (int k = 1; k < g.classes(); ++k) EXPECT_LT(g.class_rmax(k), g.class_rmax(k - 1));
}

// a few fine grains strewn over a large coarse bed: their class gets large bins (the grid stays
// within 4 x its grains + 64), and still no pair is missed
TEST(SizeClasses, StrewnFineGrainsKeepTheGridSmall)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Spheres s;
  for (int i = 0; i < 4000; ++i) s.add(200.0 * u(rng), 200.0 * u(rng), 200.0 * u(rng), 4.0);
  for (int i = 0; i < 20; ++i) s.add(200.0 * u(rng), 200.0 * u(rng), 200.0 * u(rng), 0.5);
  mcg::SizeClassGrid g;
  EXPECT_EQ(gridded(s, 1.0, 0.3, g), brute(s, 1.0, 0.3));
  ASSERT_EQ(g.classes(), 2);
  EXPECT_EQ(g.class_count(1), 20);
  EXPECT_GT(g.class_bin(1), 10.0);
  EXPECT_LE(g.bins(), std::size_t(4 * 4020 + 2 * 64));
}

// what the classes are for: a grain at the fine end looks at candidates near its own size,
// not at those in reach of the coarsest contact (one grid sized for the largest grain)
TEST(SizeClasses, FineGrainsScanFewCandidates)
{
  Spheres s;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  // a simple-cubic lattice of fine grains (r = 0.5, spacing 1.05) below a lattice of coarse
  // ones (r = 2, spacing 4.2)
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 10; ++k) s.add(1.05 * i + u(rng), 1.05 * j + u(rng), 1.05 * k + u(rng), 0.5);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 3; ++k) s.add(4.2 * i + 2.0, 4.2 * j + 2.0, 12.7 + 4.2 * k, 2.0);
  mcg::SizeClassGrid g;
  long scanned = 0;
  const Pairs got = gridded(s, 1.0, 0.3, g, &scanned);
  EXPECT_EQ(got, brute(s, 1.0, 0.3));
  // per fine grain and direction (j > i): at most ~4 x the true neighbours of a simple-cubic
  // lattice within 1.3 (6 + 12 at sqrt 2 > 1.3: 6), where one grid for r = 2 scans ~(4.3)^3
  const long fine = 4000;
  EXPECT_LT(static_cast<double>(scanned) / fine, 3.0 * 6.0);
}

TEST(SizeClasses, EmptyOneAndCoincident)
{
  Spheres s;
  mcg::SizeClassGrid g;
  EXPECT_TRUE(gridded(s, 1.0, 0.1, g).empty());
  s.add(1.0, 1.0, 1.0, 0.5);
  EXPECT_TRUE(gridded(s, 1.0, 0.1, g).empty());
  s.add(1.0, 1.0, 1.0, 0.5);  // two at one place (an overlap a level change may leave)
  s.add(1.0, 1.0, 1.0, 0.1);
  EXPECT_EQ(gridded(s, 1.0, 0.1, g), brute(s, 1.0, 0.1));
  EXPECT_EQ(gridded(s, 1.0, 0.1, g).size(), 3u);
}

}  // namespace
