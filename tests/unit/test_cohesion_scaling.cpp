// Unit tests of physics/cohesion_scaling.h: the sjkr area and pull-off closed forms against
// direct evaluations, and the per-law energy density.
#include <gtest/gtest.h>

#include <cmath>

#include "cohesion_scaling.h"

using namespace mcg;

/* Break caught: the lens area with a sign slip (negative area), or the area of the smaller
   sphere's cross-section for the lens */
TEST(Cohesion, AreaIsTheIntersectionCircle)
{
  for (double r2 : {0.5e-3, 2.0e-3}) {
    const double r1 = 0.5e-3, d = 0.02e-3, r = r1 + r2 - d;
    // the circle's radius a from the two spheres' intersection: x = (r^2 + r1^2 - r2^2) / (2 r)
    const double x = (r * r + r1 * r1 - r2 * r2) / (2.0 * r), a2 = r1 * r1 - x * x;
    EXPECT_NEAR(sjkr_area(r, r1, r2) / (M_PI * a2), 1.0, 1e-12);
    // small overlap: 2 pi R* delta
    const double rs = r1 * r2 / (r1 + r2);
    EXPECT_NEAR(sjkr_area(r1 + r2 - 1e-9, r1, r2) / (2.0 * M_PI * rs * 1e-9), 1.0, 1e-5);
  }
  EXPECT_EQ(sjkr_area(1.0e-3, 0.5e-3, 0.5e-3), 0.0);
}

/* The pull-off force: the largest net attraction over the overlap, found here by a scan.
   Break caught: a factor 2 in the optimum overlap, k^2 for k^3 */
TEST(Cohesion, PullOffIsTheLargestAttraction)
{
  const double k = 3.0e4, Es = 5.0e6, Rs = 0.25e-3;
  double best = 0.0;
  for (int i = 1; i < 200000; ++i) {
    const double d = 1e-12 * i;
    best = std::fmax(best, 2.0 * M_PI * k * Rs * d - 4.0 / 3.0 * Es * std::sqrt(Rs) * d * std::sqrt(d));
  }
  EXPECT_NEAR(best / sjkr_hertz_pull_off(k, Es, Rs), 1.0, 1e-6);
}

/* Break caught: l3 with k unscaled, or l^3 for l^2 */
TEST(Cohesion, DensityPerLaw)
{
  for (double l : {std::cbrt(2.0), 2.0, 4.0}) {
    EXPECT_EQ(cohesion_density(1.0, l, l, Scaling::L2), 1.0);
    EXPECT_NEAR(cohesion_density(1.0, l, l, Scaling::L3), l * l, 1e-12);
    EXPECT_NEAR(cohesion_density(1.0, l, l, Scaling::SDSFric), l * l, 1e-12);
  }
  EXPECT_NEAR(cohesion_density(2.0, 1.0, 4.0, Scaling::L3), 0.5 * 2.0 * (1.0 + 16.0), 1e-12);
}
