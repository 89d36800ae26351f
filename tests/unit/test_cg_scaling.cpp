// Unit tests of physics/cg_scaling.h: the scaling laws of Brandt et al. (2024), section 3.1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cg_scaling.h"
#include "integrate_contact.h"

using namespace mcg;

namespace {
const ContactParams P{1000.0, 800.0, 0.9, 0.5};
const double L[] = {1.0, std::cbrt(2.0), 2.0, std::cbrt(4.0) * 2.0, 4.0, 6.0};
double meff_of(double l) { return 0.5 * 1.3e-6 * l * l * l; }  // two equal grains
}  // namespace

TEST(Scaling, ParseAndName)
{
  Scaling s;
  EXPECT_EQ(N_SCALING_LAWS, 5);  // off, l2, l3, sds, sds-fric
  for (const ScalingLaw &k : SCALING_LAWS) {
    ASSERT_TRUE(parse_scaling(k.name, s)) << k.name;
    EXPECT_EQ(s, k.law);
    EXPECT_STREQ(scaling_name(s), k.name);
  }
  EXPECT_FALSE(parse_scaling("l4", s));
  EXPECT_FALSE(parse_scaling("", s));
  EXPECT_FALSE(parse_scaling(nullptr, s));
}

TEST(Scaling, DampingRatioInvertsRestitution)
{
  for (double e : {0.05, 0.3, 0.5, 0.8, 0.9, 0.99}) EXPECT_NEAR(restitution_from_ratio(damping_ratio(e)), e, 1e-12);
  EXPECT_EQ(damping_ratio(1.0), 0.0);
}

TEST(Scaling, L3KeepsCollisionTimeRestitutionAndAbsoluteOverlap)
{
  const double t1 = collision_time(P.kn, meff_of(1), P.e);
  const double d1 = max_overlap(P.kn, meff_of(1), P.e, 1.0);
  for (double l : L) {
    const ContactParams g = same_factor(P, l, Scaling::L3);
    EXPECT_NEAR(g.kn, l * l * l * P.kn, 1e-9 * g.kn);
    EXPECT_NEAR(g.kt, l * l * l * P.kt, 1e-9 * g.kt);
    EXPECT_EQ(g.e, P.e);
    EXPECT_EQ(g.mu, P.mu);
    EXPECT_NEAR(collision_time(g.kn, meff_of(l), g.e), t1, 1e-12 * t1);
    EXPECT_NEAR(max_overlap(g.kn, meff_of(l), g.e, 1.0), d1, 1e-12 * d1);
    // gamma_n = l^3 gamma_n,p (paper after eq. 13)
    EXPECT_NEAR(gamma_from_restitution(g.kn, meff_of(l), g.e),
                l * l * l * gamma_from_restitution(P.kn, meff_of(1), P.e), 1e-9);
  }
}

TEST(Scaling, L2ScalesCollisionTimeAndKeepsRelativeOverlap)
{
  const double t1 = collision_time(P.kn, meff_of(1), P.e);
  const double d1 = max_overlap(P.kn, meff_of(1), P.e, 1.0);
  for (double l : L) {
    const ContactParams g = same_factor(P, l, Scaling::L2);
    EXPECT_NEAR(g.kn, l * P.kn, 1e-9 * g.kn);
    EXPECT_NEAR(collision_time(g.kn, meff_of(l), g.e), l * t1, 1e-12 * l * t1);
    EXPECT_NEAR(max_overlap(g.kn, meff_of(l), g.e, 1.0) / l, d1, 1e-12 * d1);
    // gamma_n = l^2 gamma_n,p
    EXPECT_NEAR(gamma_from_restitution(g.kn, meff_of(l), g.e),
                l * l * gamma_from_restitution(P.kn, meff_of(1), P.e), 1e-9);
  }
}

TEST(Scaling, SdsRestitutionAndFriction)
{
  for (double l : L) {
    const double n = l * l * l;
    const ContactParams s = same_factor(P, l, Scaling::SDS);
    const ContactParams f = same_factor(P, l, Scaling::SDSFric);
    EXPECT_NEAR(s.e, std::pow(P.e, std::sqrt(n)), 1e-12);
    EXPECT_NEAR(s.kn, n * P.kn, 1e-9 * s.kn);
    EXPECT_EQ(s.mu, P.mu);
    EXPECT_NEAR(f.mu, P.mu / std::sqrt(l), 1e-12);
    EXPECT_EQ(f.e, s.e);
    // the tangential/normal damping ratio of the particles is kept
    const ContactCoeffs c = coeffs(s), c1 = coeffs(P);
    EXPECT_NEAR(c.ct / c.cn, c1.ct / c1.cn, 1e-12);
  }
}

TEST(Scaling, OffIsIdentity)
{
  const ContactParams g = same_factor(P, 4.0, Scaling::Off);
  EXPECT_EQ(g.kn, P.kn);
  EXPECT_EQ(g.e, P.e);
}

TEST(Scaling, MixedIsArithmeticMeanOfSameFactorSets)
{
  for (const ScalingLaw &law : SCALING_LAWS) {
    const Scaling s = law.law;
    if (s == Scaling::Off) continue;
    const ContactParams a = same_factor(P, 1.0, s), b = same_factor(P, 4.0, s);
    const ContactParams m = mixed_factor(P, 1.0, 4.0, s), m2 = mixed_factor(P, 4.0, 1.0, s);
    EXPECT_DOUBLE_EQ(m.kn, 0.5 * (a.kn + b.kn));
    EXPECT_DOUBLE_EQ(m.kt, 0.5 * (a.kt + b.kt));
    EXPECT_DOUBLE_EQ(m.e, 0.5 * (a.e + b.e));
    EXPECT_DOUBLE_EQ(m.mu, 0.5 * (a.mu + b.mu));
    EXPECT_DOUBLE_EQ(m.kn, m2.kn);  // symmetric
    const ContactParams same = mixed_factor(P, 2.0, 2.0, s), direct = same_factor(P, 2.0, s);
    EXPECT_DOUBLE_EQ(same.kn, direct.kn);
  }
}

TEST(Scaling, CoeffsGiveDampingOfActualPair)
{
  const ContactCoeffs c = coeffs(P);
  for (double m : {1e-7, 1e-6, 3e-5}) {
    EXPECT_NEAR(c.cn * std::sqrt(m), gamma_from_restitution(P.kn, m, P.e), 1e-12);
    EXPECT_NEAR(c.ct * std::sqrt(m), gamma_from_restitution(P.kt, m, P.e), 1e-12);
  }
}

TEST(Scaling, ParamsMixingAveragesTheDampings)
{
  const double mp = 1.3e-6;
  for (const ScalingLaw &law : SCALING_LAWS) {
    const Scaling s = law.law;
    if (s == Scaling::Off) continue;
    const double la = 1.0, lb = 2.0, ma = mp, mb = 8.0 * mp;
    const ContactParams a = same_factor(P, la, s), b = same_factor(P, lb, s);
    const ContactCoeffs c = mixed_coeffs(P, la, lb, s, Mixing::Params, ma, mb);
    const double meff = ma * mb / (ma + mb);
    const double ga = gamma_from_restitution(a.kn, 0.5 * ma, a.e), gb = gamma_from_restitution(b.kn, 0.5 * mb, b.e);
    EXPECT_NEAR(c.cn * std::sqrt(meff), 0.5 * (ga + gb), 1e-12 * (ga + gb));
    EXPECT_DOUBLE_EQ(c.kn, 0.5 * (a.kn + b.kn));
    // unknown masses or equal factors: the restitution rule
    const ContactCoeffs r = coeffs(mixed_factor(P, la, lb, s));
    EXPECT_DOUBLE_EQ(mixed_coeffs(P, la, lb, s, Mixing::Params, 0.0, mb).cn, r.cn);
    EXPECT_DOUBLE_EQ(mixed_coeffs(P, la, lb, s, Mixing::Restitution, ma, mb).cn, r.cn);
    EXPECT_DOUBLE_EQ(mixed_coeffs(P, 2.0, 2.0, s, Mixing::Params, mb, mb).cn, coeffs(same_factor(P, 2.0, s)).cn);
  }
}

TEST(Scaling, NoNaNUpToFactor32)
{
  // SDS: e_p^(l^1.5) underflows for large l; it is kept at E_MIN, and every coefficient is finite
  for (const ScalingLaw &law : SCALING_LAWS)
    for (double la = 1.0; la <= 32.0 + 1e-9; la *= std::cbrt(2.0))
      for (double lb : {1.0, 4.0, 32.0}) {
        for (Mixing mix : {Mixing::Restitution, Mixing::Params}) {
          const double ma = 1e-6 * la * la * la, mb = 1e-6 * lb * lb * lb;
          const ContactCoeffs c = mixed_coeffs(P, la, lb, law.law, mix, ma, mb);
          EXPECT_TRUE(std::isfinite(c.kn) && std::isfinite(c.kt) && std::isfinite(c.mu) && std::isfinite(c.cn) &&
                      std::isfinite(c.ct))
              << law.name << " " << la << " " << lb;
          EXPECT_GE(c.cn, 0.0);
        }
        const ContactParams g = same_factor(P, la, law.law);
        EXPECT_GE(g.e, E_MIN);
        EXPECT_TRUE(std::isfinite(collision_time(g.kn, 1e-6, g.e)));
      }
  // 0.8^(32^1.5) is 1e-41: clamped
  ContactParams p = P;
  p.e = 0.8;
  EXPECT_DOUBLE_EQ(same_factor(p, 32.0, Scaling::SDS).e, E_MIN);
}

TEST(Scaling, DashpotStability)
{
  EXPECT_DOUBLE_EQ(dashpot_stability(2.0, 1.0, 1.0), 2.0);
  EXPECT_LT(dashpot_stability(gamma_from_restitution(1000.0, 6.5e-7, 0.9), 6.5e-7, 3.2e-6), 0.02);
}

namespace {
// a head-on linear spring-dashpot collision integrated directly (integrate_contact.h, 2e5
// steps per undamped half period): m x'' = -k x - gamma x'
Measured integrate_collision(double k, double m, double gamma, double v)
{
  return integrate_contact([&](double x, double u) { return (-k * x - gamma * u) / m; }, v,
                           M_PI * std::sqrt(m / k) / 2e5);
}
}  // namespace

// the header's damping, collision time and overlap against a direct integration of the
// equation of motion (independent of its closed forms): a wrong factor in gamma (2 sqrt(m k)),
// in t_c or in the overlap fails
TEST(Scaling, DashpotAgainstIntegratedCollision)
{
  for (double e : {0.3, 0.8, 0.9})
    for (double l : {1.0, 2.0, 4.0})
      for (Scaling s : {Scaling::L2, Scaling::L3}) {
        const ContactParams g = same_factor(P, l, s);
        const double m = meff_of(l), v = 0.7;
        const double gamma = gamma_from_restitution(g.kn, m, e);
        const Measured r = integrate_collision(g.kn, m, gamma, v);
        EXPECT_NEAR(r.e, e, 1e-7) << "l " << l;
        EXPECT_NEAR(r.tc, collision_time(g.kn, m, e), 1e-7 * r.tc) << "l " << l;
        EXPECT_NEAR(r.xmax, max_overlap(g.kn, m, e, v), 1e-7 * r.xmax) << "l " << l;
      }
}
