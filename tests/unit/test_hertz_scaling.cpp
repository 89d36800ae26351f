// Unit tests of physics/hertz_scaling.h: the Hertz contact's closed forms against a direct
// integration, and its CG scaling laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hertz_scaling.h"
#include "integrate_contact.h"

using namespace mcg;

namespace {
const HertzMaterial P{5e6, 0.25, 0.9, 0.5};  // a soft primary material (E 5 MPa)
const double RP = 0.5e-3, MP = 2500.0 * M_PI / 6.0 * 1e-9;  // primary radius and mass

/* two equal spheres (modulus E, radius R, mass m each) colliding head on at v, integrated with
   RK4 (integrate_contact.h): independent of the closed forms */
Measured integrate(double E, double nu, double e, double R, double m, double v)
{
  const double Es = effective_modulus(E, nu, E, nu), Rs = effective_radius(R, R), ms = 0.5 * m;
  return integrate_contact([&](double x, double u) { return -hertz_normal_force(Es, Rs, ms, e, x, u) / ms; }, v,
                           hertz_collision_time(ms, Rs, Es, v) / 200000.0);
}
}  // namespace

/* Break caught: a wrong constant in hertz_collision_time (2.94 for 2.87) or the 15/16 of the
   peak overlap; a damping that makes the restitution depend on the impact speed */
TEST(Hertz, ClosedFormsAgainstADirectIntegration)
{
  const double Es = effective_modulus(P.E, P.nu, P.E, P.nu), Rs = effective_radius(RP, RP);
  for (double v : {0.05, 0.5, 5.0}) {
    const Measured r = integrate(P.E, P.nu, 1.0, RP, MP, v);
    EXPECT_NEAR(r.tc / hertz_collision_time(0.5 * MP, Rs, Es, v), 1.0, 1e-5) << "v " << v;
    EXPECT_NEAR(r.xmax / hertz_max_overlap(0.5 * MP, Rs, Es, v), 1.0, 1e-6) << "v " << v;
    EXPECT_NEAR(r.e, 1.0, 1e-6);
  }
  // t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5), the usual rounding of the constant
  const double v = 1.0;
  EXPECT_NEAR(hertz_collision_time(0.5 * MP, Rs, Es, v) / std::pow(0.25 * MP * MP / (Rs * Es * Es * v), 0.2), 2.87, 0.002);
  // LIGGGHTS' damping: the restitution is the same at every impact speed (the damped Hertz
  // equation is scale-free), and it is the coefficient given (to 1e-5)
  for (double e : {0.5, 0.9}) {
    const double e1 = integrate(P.E, P.nu, e, RP, MP, 0.05).e, e2 = integrate(P.E, P.nu, e, RP, MP, 5.0).e;
    EXPECT_NEAR(e1 / e2, 1.0, 1e-6) << "e " << e;
    EXPECT_NEAR(e1, e, 1e-5) << "e " << e;
  }
}

/* Break caught: l2 with a scaled modulus, or l3 with l^3 for l^(5/2) */
TEST(Hertz, ScalingLawsKeepWhatTheySay)
{
  const double Es = effective_modulus(P.E, P.nu, P.E, P.nu), Rs = effective_radius(RP, RP), v = 0.7;
  const double tc1 = hertz_collision_time(0.5 * MP, Rs, Es, v), d1 = hertz_max_overlap(0.5 * MP, Rs, Es, v);
  for (double l : {2.0, std::cbrt(2.0), 4.0}) {
    const double m = l * l * l * MP, R = l * RP;
    const HertzMaterial g2 = hertz_same_factor(P, l, Scaling::L2), g3 = hertz_same_factor(P, l, Scaling::L3);
    EXPECT_EQ(g2.E, P.E);
    EXPECT_EQ(g2.e, P.e);
    // l2: the relative overlap and the restitution kept, the collision time l times the primary's
    const Measured r2 = integrate(g2.E, g2.nu, g2.e, R, m, v);
    const Measured p2 = integrate(P.E, P.nu, P.e, RP, MP, v);
    EXPECT_NEAR(r2.xmax / R, p2.xmax / RP, 1e-6 * p2.xmax / RP) << "l " << l;
    EXPECT_NEAR(r2.tc / (l * p2.tc), 1.0, 1e-5) << "l " << l;
    EXPECT_NEAR(r2.e / p2.e, 1.0, 1e-6) << "l " << l;
    // l3: the absolute overlap and the collision time kept; the force at an overlap l^3 times
    EXPECT_NEAR(g3.E, std::pow(l, 2.5) * P.E, 1e-9 * g3.E);
    const double Es3 = effective_modulus(g3.E, g3.nu, g3.E, g3.nu), Rs3 = effective_radius(R, R);
    EXPECT_NEAR(hertz_collision_time(0.5 * m, Rs3, Es3, v) / tc1, 1.0, 1e-12) << "l " << l;
    EXPECT_NEAR(hertz_max_overlap(0.5 * m, Rs3, Es3, v) / d1, 1.0, 1e-12) << "l " << l;
    EXPECT_NEAR(hertz_normal_force(Es3, Rs3, 0.5 * m, 1.0, d1, 0.0) / hertz_normal_force(Es, Rs, 0.5 * MP, 1.0, d1, 0.0),
                l * l * l, 1e-9 * l * l * l);
    // sds and sds-fric as the linear laws: restitution e^sqrt(l^3), friction mu / sqrt(l)
    const HertzMaterial gs = hertz_same_factor(P, l, Scaling::SDSFric);
    EXPECT_NEAR(gs.e, std::pow(P.e, std::sqrt(l * l * l)), 1e-12);
    EXPECT_NEAR(gs.mu, P.mu / std::sqrt(l), 1e-12);
    EXPECT_EQ(gs.E, g3.E);
  }
  // a mixed pair: the mean of the two same-factor materials, the pair's own geometry
  const HertzMaterial m14 = hertz_mixed_factor(P, 1.0, 4.0, Scaling::L3);
  EXPECT_NEAR(m14.E, 0.5 * (1.0 + 32.0) * P.E, 1e-9 * m14.E);
  EXPECT_NEAR(effective_radius(RP, 4 * RP), 0.8 * RP, 1e-18);
}

/* The per-contact coefficients that hertz/cg's table holds for every factor pair, against a
   direct evaluation of the rules. Break caught: a mixed pair's modulus from the product (or
   the larger) of the two factors, the damping without LIGGGHTS' 2 sqrt(5/6), the restitution
   of sds taken at the primary value */
TEST(Hertz, PerLevelCoefficientsAreTheRulesEvaluated)
{
  const HertzPair p{2.0e6, 0.8e6, 0.8, 0.4};
  const Scaling laws[] = {Scaling::L2, Scaling::L3, Scaling::SDS, Scaling::SDSFric};
  const double levels[] = {1.0, std::cbrt(2.0), 2.0, 4.0};
  for (Scaling s : laws)
    for (double la : levels)
      for (double lb : levels) {
        const bool l25 = s != Scaling::L2;
        const double fa = l25 ? std::pow(la, 2.5) : 1.0, fb = l25 ? std::pow(lb, 2.5) : 1.0;
        const bool sds = s == Scaling::SDS || s == Scaling::SDSFric;
        const double ea = sds ? std::pow(p.e, std::pow(la, 1.5)) : p.e, eb = sds ? std::pow(p.e, std::pow(lb, 1.5)) : p.e;
        const double e = 0.5 * (ea + eb);
        const double mua = s == Scaling::SDSFric ? p.mu / std::sqrt(la) : p.mu;
        const double mub = s == Scaling::SDSFric ? p.mu / std::sqrt(lb) : p.mu;
        const double zeta = -std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI);
        const HertzCoeffs c = hertz_coeffs(p, la, lb, s);
        EXPECT_NEAR(c.Estar, 0.5 * (fa + fb) * p.Estar, 1e-12 * c.Estar) << la << " " << lb;
        EXPECT_NEAR(c.Gstar, 0.5 * (fa + fb) * p.Gstar, 1e-12 * c.Gstar) << la << " " << lb;
        EXPECT_NEAR(c.mu, 0.5 * (mua + mub), 1e-12);
        EXPECT_NEAR(c.damp, 2.0 * std::sqrt(5.0 / 6.0) * zeta, 1e-12) << la << " " << lb;
      }
}

/* Growth's work on a Hertz contact is the change of its elastic energy, R* changing with the
   growing radius: the integral of F d(overlap) along the growth path, evaluated here by
   quadrature. Break caught: R* held at the start radius, the linear (kn/2) delta^2 form */
TEST(Hertz, GrowthWorkIsTheEnergyChange)
{
  const double Es = 3.0e6, rj = 0.6e-3, dist = 1.05e-3, r0 = 0.46e-3, r1 = 0.5e-3;
  for (double partner : {rj, 0.0}) {
    const double d = partner > 0.0 ? dist : 0.43e-3;  // a wall: the gap
    double w = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {  // midpoint rule over the radius; d(overlap) = dr
      const double r = r0 + (k + 0.5) * (r1 - r0) / n, ov = r + partner - d;
      const double Rs = partner > 0.0 ? r * partner / (r + partner) : r;
      if (ov > 0.0) {
        // F = (4/3) E* sqrt(R*) ov^1.5, plus the energy change from R* at fixed overlap
        const double dRs = partner > 0.0 ? partner * partner / ((r + partner) * (r + partner)) : 1.0;
        w += (4.0 / 3.0 * Es * std::sqrt(Rs) * ov * std::sqrt(ov) +
              8.0 / 15.0 * Es * 0.5 / std::sqrt(Rs) * dRs * ov * ov * std::sqrt(ov)) * (r1 - r0) / n;
      }
    }
    EXPECT_NEAR(hertz_growth_work(Es, r0, r1, partner, d) / w, 1.0, 1e-6) << "partner " << partner;
  }
}
