// Residence-time records of entities standing for many primaries (src-plugin/physics/residence.h):
// the moments of the per-primary distribution stay exact through zone time, refinement and merges.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "residence.h"

using mcg::residence::Record;

namespace {
// exact per-primary bookkeeping beside the records: a grain is a list of primaries' times
struct Grain {
  std::vector<double> tau;
  Record rec{0.0, 0.0};
  void add(double dt)
  {
    for (double &t : tau) t += dt;
    mcg::residence::add(rec, dt);
  }
  double mean() const
  {
    double s = 0;
    for (double t : tau) s += t;
    return s / tau.size();
  }
  double m2() const
  {
    double s = 0;
    for (double t : tau) s += t * t;
    return s / tau.size();
  }
};

Grain merge(const Grain &a, const Grain &b)
{
  Grain m;
  m.tau = a.tau;
  m.tau.insert(m.tau.end(), b.tau.begin(), b.tau.end());
  m.rec = mcg::residence::merge(a.rec, b.rec, double(a.tau.size()) / m.tau.size());
  return m;
}
}  // namespace

TEST(Residence, ZoneTimeAddsToEveryPrimary)
{
  Grain g;
  g.tau.assign(8, 0.0);
  g.add(0.01);
  g.add(0.004);
  EXPECT_DOUBLE_EQ(g.rec.mean, 0.014);
  EXPECT_NEAR(g.rec.m2, 0.014 * 0.014, 1e-18);
  EXPECT_NEAR(mcg::residence::variance(g.rec), 0.0, 1e-18);
}

TEST(Residence, OneMergeOfEqualGrainsIsExact)
{
  Grain a, b;
  a.tau.assign(8, 0.0);
  b.tau.assign(8, 0.0);
  a.add(0.02);  // a passed the zone, b did not
  Grain m = merge(a, b);
  m.add(0.005);  // then the merged grain passes for 5 ms
  EXPECT_NEAR(m.rec.mean, m.mean(), 1e-15);
  EXPECT_NEAR(m.rec.m2, m.m2(), 1e-15);
  double lo, hi;
  mcg::residence::two_point(m.rec, lo, hi);
  EXPECT_NEAR(lo, 0.005, 1e-12);  // b's primaries
  EXPECT_NEAR(hi, 0.025, 1e-12);  // a's primaries
}

TEST(Residence, MomentsExactThroughRefineAndRepeatedMerges)
{
  // four grains with different histories, merged pairwise twice, refined (children copy),
  // zone time in between: mean and second moment of the primaries match at every stage
  std::vector<Grain> g(4);
  for (int k = 0; k < 4; ++k) {
    g[k].tau.assign(1, 0.0);
    g[k].add(0.003 * (k + 1) * (k % 2));
  }
  Grain ab = merge(g[0], g[1]), cd = merge(g[2], g[3]);
  ab.add(0.002);
  Grain all = merge(ab, cd);
  all.add(0.007);
  EXPECT_NEAR(all.rec.mean, all.mean(), 1e-15);
  EXPECT_NEAR(all.rec.m2, all.m2(), 1e-15);
  // refinement: a child represents part of the primaries and copies the record; the union of
  // the children's records is the parent's
  Grain child = all;
  child.add(0.001);
  all.add(0.001);
  EXPECT_NEAR(child.rec.mean, all.mean(), 1e-15);
  EXPECT_GT(mcg::residence::variance(all.rec), 0.0);
  // unequal shares (a merge of a 1-primary and a 3-primary record)
  Grain one, three;
  one.tau.assign(1, 0.0);
  three.tau.assign(3, 0.0);
  one.add(0.01);
  Grain u = merge(one, three);
  EXPECT_NEAR(u.rec.mean, 0.0025, 1e-15);
  EXPECT_NEAR(mcg::residence::variance(u.rec), u.m2() - u.mean() * u.mean(), 1e-15);
}
