// Unit tests of physics/inherit.h: how new entities inherit per-atom properties.
#include <gtest/gtest.h>

#include "inherit.h"

using mcg::Inherit;
using mcg::InheritRules;

TEST(Inherit, IntensiveChildrenCopyAndMergesAreMassWeighted)
{
  const double p[2] = {0.3, -7.0};
  double out[2] = {0.0, 0.0};
  mcg::inherit_child(Inherit::Intensive, p, 1.0, 8.0, out, 2);
  EXPECT_EQ(out[0], 0.3);
  EXPECT_EQ(out[1], -7.0);
  const double a[1] = {0.2}, b[1] = {0.5};
  double m[1] = {0.0};
  mcg::inherit_merged(Inherit::Intensive, a, b, 1.0, 2.0, m, 1);
  EXPECT_NEAR(m[0], 0.4, 1e-15);
  // equal values stay exactly equal, whatever the masses
  mcg::inherit_merged(Inherit::Intensive, p, p, 0.3, 0.7, out, 2);
  EXPECT_EQ(out[0], 0.3);
  EXPECT_EQ(out[1], -7.0);
}

TEST(Inherit, ExtensiveChildrenSplitByMassAndMergesSum)
{
  // the masses of fix mcg/refine's children: m / k, the last one the remainder
  const double mp = 1.0471975511965977e-05, vp[3] = {1.0, -3.0, 0.25};
  const int k = 8;
  double left = mp, sum[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < k; ++c) {
    const double mc = (c == k - 1) ? left : mp / k;
    left -= mc;
    double out[3] = {9.0, 9.0, 9.0};
    mcg::inherit_child(Inherit::Extensive, vp, mc, mp, out, 3);
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(out[d], vp[d] / k, 1e-15);
      sum[d] += out[d];
    }
  }
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(sum[d], vp[d], 4e-16 * k);
  const double a[1] = {1.0}, b[1] = {2.0};
  double m[1] = {0.0};
  mcg::inherit_merged(Inherit::Extensive, a, b, 1.0, 5.0, m, 1);
  EXPECT_EQ(m[0], 3.0);
}

TEST(Inherit, StateIsCopiedAndKeptOnlyWhereThePartnersAgree)
{
  const double p[1] = {1.0};
  double out[1] = {-1.0};
  mcg::inherit_child(Inherit::State, p, 1.0, 8.0, out, 1);
  EXPECT_EQ(out[0], 1.0);
  const double zero[1] = {0.0}, one[1] = {1.0};
  out[0] = -1.0;  // the default
  mcg::inherit_merged(Inherit::State, one, one, 1.0, 2.0, out, 1);
  EXPECT_EQ(out[0], 1.0);
  out[0] = -1.0;
  mcg::inherit_merged(Inherit::State, zero, one, 1.0, 2.0, out, 1);
  EXPECT_EQ(out[0], -1.0);  // no mean of two flags: the default
  // several columns: all or nothing
  const double a[2] = {1.0, 2.0}, b[2] = {1.0, 3.0};
  double o2[2] = {-1.0, -1.0};
  mcg::inherit_merged(Inherit::State, a, b, 1.0, 1.0, o2, 2);
  EXPECT_EQ(o2[0], -1.0);
  EXPECT_EQ(o2[1], -1.0);
}

TEST(Inherit, ResetKeepsTheDefault)
{
  const double p[2] = {3.0, 4.0};
  double out[2] = {0.0, -1.0};
  mcg::inherit_child(Inherit::Reset, p, 1.0, 8.0, out, 2);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], -1.0);
  mcg::inherit_merged(Inherit::Reset, p, p, 1.0, 1.0, out, 2);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], -1.0);
}

TEST(InheritRules, LiggghtsBookkeepingIsResetAndPowersAreExtensive)
{
  InheritRules r = mcg::liggghts_rules();
  EXPECT_EQ(r.classify("n_neighs_mesh_floor"), Inherit::Reset);
  EXPECT_EQ(r.classify("n_neighs_mesh_floor_fix_neighlist_out_floor"), Inherit::Reset);
  EXPECT_EQ(r.classify("release_fix_insert_stream"), Inherit::Reset);
  EXPECT_EQ(r.classify("nneighs_full"), Inherit::Reset);
  EXPECT_EQ(r.classify("directionalHeatFlux"), Inherit::Reset);
  EXPECT_EQ(r.classify("dragforce"), Inherit::Extensive);
  EXPECT_EQ(r.classify("convectiveHeatFlux"), Inherit::Extensive);
  // anything else keeps the old rule: intensive
  EXPECT_EQ(r.classify("Temp"), Inherit::Intensive);
  EXPECT_EQ(r.classify("coatingFraction"), Inherit::Intensive);
  EXPECT_EQ(r.classify("n_neighs"), Inherit::Intensive);
  // the owner's own mark
  EXPECT_EQ(r.classify("anything", true), Inherit::Reset);
}

TEST(InheritRules, DerivedIdsOfWallsOutletsAndTransportEquations)
{
  InheritRules r = mcg::liggghts_rules();
  r.add_wall("floor");
  r.add_massflow("out");
  r.add_sieve("sv");
  r.add_transport("heatFlux", "heatSource", true);
  r.add_transport("speciesFlux", "speciesSource", false);
  EXPECT_EQ(r.classify("history_floor"), Inherit::Reset);
  EXPECT_EQ(r.classify("force_floor"), Inherit::Reset);
  EXPECT_EQ(r.classify("history_other"), Inherit::Intensive);
  EXPECT_EQ(r.classify("massflow_out"), Inherit::State);
  EXPECT_EQ(r.classify("massflowSieve_sv"), Inherit::Reset);
  EXPECT_EQ(r.classify("heatFlux"), Inherit::Extensive);
  EXPECT_EQ(r.classify("heatSource"), Inherit::Extensive);
  // without a capacity the flux is a rate of the quantity itself
  EXPECT_EQ(r.classify("speciesFlux"), Inherit::Intensive);
}

TEST(InheritRules, UserExtensiveButNeverOverBookkeeping)
{
  InheritRules r = mcg::liggghts_rules();
  r.user_extensive = {"heat", "n_neighs_mesh_floor"};
  EXPECT_EQ(r.classify("heat"), Inherit::Extensive);
  EXPECT_EQ(r.classify("coat"), Inherit::Intensive);
  EXPECT_EQ(r.classify("n_neighs_mesh_floor"), Inherit::Reset);  // refused by fix mcg/factor
  EXPECT_STREQ(mcg::inherit_name(Inherit::Extensive), "extensive");
  EXPECT_STREQ(mcg::inherit_name(Inherit::Reset), "reset");
}
