// Unit tests of physics/adapt.h: the resolution number, the ladder, the decision with its
// hysteresis, and the distance to a constriction's triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "adapt.h"
#include "constriction.h"

using namespace mcg;

TEST(Adapt, ResolutionNumber)
{
  // 10 mm above a 4 mm orifice, factor 2 of 1 mm primaries: 7 diameters
  EXPECT_DOUBLE_EQ(resolution_number(0.010, 0.004, 2.0, 0.001), 7.0);
  // the distances are the same criterion
  EXPECT_NEAR(resolution_number(refine_distance(15.0, 0.004, 2.0, 0.001), 0.004, 2.0, 0.001), 15.0, 1e-12);
  EXPECT_NEAR(resolution_number(coarsen_distance(40.0, 0.004, 4.0, 0.001), 0.004, 4.0, 0.001), 40.0, 1e-12);
}

TEST(Adapt, Ladder)
{
  const Ladder a({1, 4, 2, 2});  // any order, duplicates merged
  EXPECT_EQ(Ladder({2, 2.0000000001, 1}).size(), 2);  // within the tolerance too
  ASSERT_EQ(a.size(), 3);
  EXPECT_EQ(a.coarsest(), 4.0);
  EXPECT_EQ(a.finest(), 1.0);
  EXPECT_EQ(a.finer(4.0), 2.0);
  EXPECT_EQ(a.finer(2.0), 1.0);
  EXPECT_EQ(a.finer(1.0), 0.0);
  EXPECT_EQ(a.coarser(1.0), 2.0);
  EXPECT_EQ(a.coarser(4.0), 0.0);
  // a cbrt(2) intermediate lies between two levels
  const double mid = std::cbrt(2.0);
  EXPECT_FALSE(a.is_level(mid));
  EXPECT_EQ(a.finer(mid), 1.0);
  EXPECT_EQ(a.coarser(mid), 2.0);
  EXPECT_TRUE(a.contains(mid));
  EXPECT_FALSE(a.contains(8.0));
  EXPECT_FALSE(a.contains(0.5));
  const Ladder h = Ladder::halving(16, 2);
  ASSERT_EQ(h.size(), 4);
  EXPECT_EQ(h.level(3), 2.0);
  EXPECT_EQ(h.largest_step(), 2.0);
  EXPECT_EQ(Ladder({8, 2}).largest_step(), 4.0);
}

TEST(Adapt, DecisionAndHysteresis)
{
  const Ladder a({4, 2, 1});
  EXPECT_TRUE(ladder_hysteresis_ok(a, 15, 40));
  EXPECT_FALSE(ladder_hysteresis_ok(a, 15, 30));  // one refinement doubles N: 14.9 -> 29.8
  EXPECT_FALSE(ladder_hysteresis_ok(Ladder({8, 2}), 15, 40));  // a step of 4: needs > 60
  EXPECT_EQ(adapt_decision(a, 4, 14.9, 15, 40).action, AdaptAction::Refine);
  EXPECT_EQ(adapt_decision(a, 4, 14.9, 15, 40).target, 2.0);
  EXPECT_EQ(adapt_decision(a, 4, 100, 15, 40).action, AdaptAction::Keep);  // the coarsest
  EXPECT_EQ(adapt_decision(a, 1, 3, 15, 40).action, AdaptAction::Keep);    // the finest
  EXPECT_EQ(adapt_decision(a, 1, 41, 15, 40).action, AdaptAction::Coarsen);
  EXPECT_EQ(adapt_decision(a, 1, 41, 15, 40).target, 2.0);
  EXPECT_EQ(adapt_decision(a, 2, 25, 15, 40).action, AdaptAction::Keep);   // between the bounds
  EXPECT_EQ(adapt_decision(a, 8, 1, 15, 40).action, AdaptAction::Keep);    // off the ladder
  // an intermediate goes on coarsening unless it is too coarse where it is
  const double mid = std::cbrt(2.0);
  EXPECT_EQ(adapt_decision(a, mid, 20, 15, 40).action, AdaptAction::Coarsen);
  EXPECT_EQ(adapt_decision(a, mid, 10, 15, 40).action, AdaptAction::Refine);
  EXPECT_EQ(adapt_decision(a, mid, 10, 15, 40).target, 1.0);
  // no flicker: for any N, an entity that has just refined (N doubles) does not coarsen, and
  // one that has just coarsened to a level (N halves) does not refine
  for (double n = 0.1; n < 200; n *= 1.01) {
    for (double l : {4.0, 2.0}) {
      if (adapt_decision(a, l, n, 15, 40).action == AdaptAction::Refine) {
        EXPECT_NE(adapt_decision(a, l / 2, 2 * n, 15, 40).action, AdaptAction::Coarsen) << "l " << l << " N " << n;
      }
    }
    for (double l : {1.0, 2.0}) {
      if (adapt_decision(a, l, n, 15, 40).action == AdaptAction::Coarsen) {
        EXPECT_NE(adapt_decision(a, 2 * l, n / 2, 15, 40).action, AdaptAction::Refine) << "l " << l << " N " << n;
      }
    }
  }
}

namespace {
Triangle tri(double ax, double ay, double az, double bx, double by, double bz, double cx, double cy, double cz)
{
  Triangle t;
  const double v[9] = {ax, ay, az, bx, by, bz, cx, cy, cz};
  for (int d = 0; d < 3; ++d) {
    t.a[d] = v[d];
    t.b[d] = v[3 + d];
    t.c[d] = v[6 + d];
  }
  return t;
}
}  // namespace

TEST(Adapt, PointTriangleDistance)
{
  const Triangle t = tri(0, 0, 0, 1, 0, 0, 0, 1, 0);
  const double above[3] = {0.2, 0.2, 0.5};  // over the face
  EXPECT_NEAR(std::sqrt(point_triangle_distance2(above, t)), 0.5, 1e-14);
  const double vert[3] = {-1, -1, 0};  // nearest a
  EXPECT_NEAR(point_triangle_distance2(vert, t), 2.0, 1e-14);
  const double edge[3] = {0.5, -2, 1};  // nearest the edge ab
  EXPECT_NEAR(point_triangle_distance2(edge, t), 5.0, 1e-14);
  const double hyp[3] = {1, 1, 0};  // nearest the edge bc, at (0.5, 0.5)
  EXPECT_NEAR(point_triangle_distance2(hyp, t), 0.5, 1e-14);
  const double vc[3] = {-0.5, 2, 0};  // nearest c
  EXPECT_NEAR(point_triangle_distance2(vc, t), 1.25, 1e-14);
  // against sampling the triangle densely, random points
  std::mt19937 g(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 200; ++k) {
    const double p[3] = {u(g), u(g), u(g)};
    double best = 1e300;
    const int n = 300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double q[3] = {double(i) / n, double(j) / n, 0.0};
        const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
        best = std::min(best, d2);
      }
    const double exact = point_triangle_distance2(p, t);
    EXPECT_LE(exact, best + 1e-12);
    EXPECT_NEAR(std::sqrt(exact), std::sqrt(best), 3e-3);
  }
}

TEST(Adapt, ConstrictionWidthAndBounds)
{
  // a slot 10 mm x 40 mm in the plane z = 0: width 10 mm
  const Constriction slot({tri(0, 0, 0, 0.01, 0, 0, 0.01, 0.04, 0), tri(0, 0, 0, 0.01, 0.04, 0, 0, 0.04, 0)});
  EXPECT_NEAR(slot.width(), 0.01, 1e-15);
  // a band round a gap (an open cylinder of radius 20 mm, 10 mm high): width 10 mm
  std::vector<Triangle> band;
  const int n = 24;
  for (int k = 0; k < n; ++k) {
    const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n, r = 0.02;
    band.push_back(tri(r * cos(a0), r * sin(a0), 0, r * cos(a1), r * sin(a1), 0, r * cos(a1), r * sin(a1), 0.01));
    band.push_back(tri(r * cos(a0), r * sin(a0), 0, r * cos(a1), r * sin(a1), 0.01, r * cos(a0), r * sin(a0), 0.01));
  }
  const Constriction ring(band);
  EXPECT_NEAR(ring.width(), 0.01, 1e-12);
  // the bounds hold the exact distance, for points near and far
  std::mt19937 g(11);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int k = 0; k < 500; ++k) {
    const double p[3] = {u(g), u(g), u(g)};
    for (const Constriction *c : {&slot, &ring}) {
      double lo = 0, hi = 0;
      c->bounds(p, lo, hi);
      const double d = c->distance(p);
      EXPECT_LE(lo, d + 1e-15);
      EXPECT_GE(hi, d - 1e-15);
    }
  }
  const double on_axis[3] = {0, 0, 0.005};
  EXPECT_NEAR(ring.distance(on_axis), 0.02 * std::cos(M_PI / n), 1e-12);
  EXPECT_TRUE(Constriction().empty());
}
