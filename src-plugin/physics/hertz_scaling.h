/* liggghts-mcg: coarse-graining scaling of the Hertz-Mindlin contact (LIGGGHTS' model hertz
 * with tangential history), the per-entity counterpart of cg_scaling.h's linear laws.
 *
 * Pure C++ (no LIGGGHTS includes). The contact of two spheres (moduli E_i, Poisson ratios nu_i,
 * radii R_i, masses m_i) at overlap delta, as LIGGGHTS' hertz model computes it:
 *   E* = 1 / ((1 - nu_1^2) / E_1 + (1 - nu_2^2) / E_2),  R* = R_1 R_2 / (R_1 + R_2),
 *   m* = m_1 m_2 / (m_1 + m_2),  G* = 1 / (2 (2 - nu_1)(1 + nu_1) / E_1 + 2 (2 - nu_2)(1 + nu_2) / E_2),
 *   S_n = 2 E* sqrt(R* delta),  F_n = (2/3) S_n delta = (4/3) E* sqrt(R*) delta^(3/2),
 *   S_t = 8 G* sqrt(R* delta),  gamma_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*),
 *   beta = ln e / sqrt(ln^2 e + pi^2).
 *
 * Scaling with the CG factor l of a same-factor pair (radii l R_p, masses l^3 m_p): the
 * pair's geometry scales by itself, and a law scales only the modulus (and, as the linear
 * laws, the restitution and friction):
 *   law       E                 e                  mu
 *   off       E_p               e_p                mu_p          (factors other than 1 refused)
 *   l2        E_p               e_p                mu_p          (constant relative overlap: the
 *                                                                 Hertz form of Bierwisch et al.
 *                                                                 2009; F ~ l^2, t_c ~ l)
 *   l3        l^(5/2) E_p       e_p                mu_p          (constant absolute overlap and
 *                                                                 collision time: F ~ l^3)
 *   sds       l^(5/2) E_p       e_p^sqrt(l^3)      mu_p          (simplified dissipation scaling)
 *   sds-fric  l^(5/2) E_p       e_p^sqrt(l^3)      mu_p/sqrt(l)
 * The Poisson ratio is not scaled. For l3: F = (4/3) E' sqrt(l R*) delta^(3/2) = l^3 F_p needs
 * E' = l^(5/2) E; then t_c ~ (m*^2 / (R* E*^2 v))^(1/5) and delta_max ~ (m*^2 v^4 / (R* E*^2))^(1/5)
 * are those of the primary pair. A contact of different factors uses the pair's own geometry
 * (R*, m*: Hertz's effective radius of two unequal spheres is physical) with the arithmetic
 * mean of the two same-factor material sets (E, e, mu), as the linear laws' mixed contacts.
 */
#ifndef MCG_HERTZ_SCALING_H
#define MCG_HERTZ_SCALING_H

#include <cmath>

#include "cg_scaling.h"

namespace mcg {

/* the material of one contact (per type pair, per factor pair) */
struct HertzMaterial {
  double E = 0.0;   // Young's modulus [Pa] (both bodies; a type pair's E* is formed from it)
  double nu = 0.0;  // Poisson ratio
  double e = 1.0;   // restitution coefficient, in (0, 1]
  double mu = 0.0;  // Coulomb friction coefficient
};

inline double effective_modulus(double E1, double nu1, double E2, double nu2)
{
  return 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
}

inline double effective_shear_modulus(double E1, double nu1, double E2, double nu2)
{
  return 1.0 / (2.0 * (2.0 - nu1) * (1.0 + nu1) / E1 + 2.0 * (2.0 - nu2) * (1.0 + nu2) / E2);
}

inline double effective_radius(double R1, double R2) { return R1 * R2 / (R1 + R2); }

/* the factor by which a law scales the modulus of a same-factor pair of factor l */
inline double modulus_factor(double l, Scaling s)
{
  return (s == Scaling::L3 || s == Scaling::SDS || s == Scaling::SDSFric) ? l * l * std::sqrt(l) : 1.0;
}

/* the same-factor material of factor l from the primary material p under law s */
inline HertzMaterial hertz_same_factor(const HertzMaterial &p, double l, Scaling s)
{
  HertzMaterial g = p;
  g.E = p.E * modulus_factor(l, s);
  if (s == Scaling::SDS || s == Scaling::SDSFric) g.e = std::fmax(std::pow(p.e, std::sqrt(l * l * l)), E_MIN);
  if (s == Scaling::SDSFric) g.mu = p.mu / std::sqrt(l);
  return g;
}

/* a contact of factors la and lb: the mean of the two same-factor materials */
inline HertzMaterial hertz_mixed_factor(const HertzMaterial &p, double la, double lb, Scaling s)
{
  const HertzMaterial a = hertz_same_factor(p, la, s), b = hertz_same_factor(p, lb, s);
  HertzMaterial m;
  m.E = 0.5 * (a.E + b.E);
  m.nu = p.nu;
  m.e = 0.5 * (a.e + b.e);
  m.mu = 0.5 * (a.mu + b.mu);
  return m;
}

/* LIGGGHTS' beta(e) = ln e / sqrt(ln^2 e + pi^2): the linear laws' damping ratio, negated */
inline double hertz_beta(double e) { return -damping_ratio(e); }

/* the normal force of the Hertz contact at overlap delta and normal overlap rate vn (> 0
   approaching), with LIGGGHTS' damping */
inline double hertz_normal_force(double Estar, double Rstar, double mstar, double e, double delta, double vn)
{
  if (delta <= 0.0) return 0.0;
  const double Sn = 2.0 * Estar * std::sqrt(Rstar * delta);
  const double gamma_n = -2.0 * std::sqrt(5.0 / 6.0) * hertz_beta(e) * std::sqrt(Sn * mstar);
  return 2.0 / 3.0 * Sn * delta + gamma_n * vn;
}

/* the elastic contact's peak overlap at impact speed v: (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) */
inline double hertz_max_overlap(double mstar, double Rstar, double Estar, double v)
{
  return std::pow(15.0 * mstar * v * v / (16.0 * Estar * std::sqrt(Rstar)), 0.4);
}

/* the elastic contact's duration at impact speed v: 2 delta_max / v times the integral
   int_0^1 dx / sqrt(1 - x^(5/2)) = (2/5) Gamma(2/5) Gamma(1/2) / Gamma(9/10) = 1.47164, i.e.
   2.8683 (m*^2 / (R* E*^2 v))^(1/5) */
inline double hertz_collision_time(double mstar, double Rstar, double Estar, double v)
{
  const double I = 0.4 * std::tgamma(0.4) * std::sqrt(M_PI) / std::tgamma(0.9);
  return 2.0 * I * hertz_max_overlap(mstar, Rstar, Estar, v) / v;
}


/* ---- what the hertz/cg contact model evaluates per step, per (type pair, factor pair) */

/* a type pair's primary contact: E* and G* formed from both types' E and nu (as LIGGGHTS'
   Yeff and Geff), its restitution and friction */
struct HertzPair {
  double Estar = 0.0, Gstar = 0.0, e = 1.0, mu = 0.0;
};

/* per contact: S_n = 2 Estar sqrt(R* delta), S_t = 8 Gstar sqrt(R* delta),
   gamma_{n,t} = damp sqrt(S_{n,t} m*) with damp = 2 sqrt(5/6) zeta(e) = -2 sqrt(5/6) beta */
struct HertzCoeffs {
  double Estar, Gstar, mu, damp;
};

/* the coefficients of a contact of factors la and lb: the moduli scaled by the law (the mean
   of the two same-factor moduli for a mixed pair, which is E* formed from the mean moduli: E*
   is homogeneous of degree one in the two bodies' E), restitution and friction as the linear
   laws (mixed: the means) */
inline HertzCoeffs hertz_coeffs(const HertzPair &p, double la, double lb, Scaling s)
{
  const double fa = modulus_factor(la, s), fb = modulus_factor(lb, s);
  const double f = la == lb ? fa : 0.5 * (fa + fb);
  ContactParams lin;  // restitution and friction scale as under the linear laws
  lin.e = p.e;
  lin.mu = p.mu;
  const ContactParams m = mixed_factor(lin, la, lb, s);
  return HertzCoeffs{p.Estar * f, p.Gstar * f, m.mu, 2.0 * std::sqrt(5.0 / 6.0) * damping_ratio(m.e)};
}

/* the elastic energy of a Hertz contact at overlap delta: (8/15) E* sqrt(R*) delta^(5/2) */
inline double hertz_energy(double Estar, double Rstar, double delta)
{
  if (delta <= 0.0) return 0.0;
  return 8.0 / 15.0 * Estar * std::sqrt(Rstar) * delta * delta * std::sqrt(delta);
}

/* the work growth does on a Hertz contact when a sphere grows r -> r_new against a partner of
   radius rj (0: a wall, R* = r) at centre distance (wall: gap) dist: the change of the
   contact's elastic energy, the effective radius changing with r */
inline double hertz_growth_work(double Estar, double r, double r_new, double rj, double dist)
{
  const double d0 = r + rj - dist, d1 = r_new + rj - dist;
  const double R0 = rj > 0.0 ? effective_radius(r, rj) : r, R1 = rj > 0.0 ? effective_radius(r_new, rj) : r_new;
  return hertz_energy(Estar, R1, d1) - hertz_energy(Estar, R0, d0);
}

}  // namespace mcg

#endif
