/* liggghts-mcg: coarse-graining contact scaling laws (Brandt et al. 2024, section 3.1).
 *
 * Pure C++ (no LIGGGHTS includes): parameter sets of the linear spring-dashpot model for a
 * contact of two entities with CG factors la and lb, built from the primary-particle set.
 *
 *   law       kn, kt      restitution e          friction mu
 *   off       kn_p        e_p                    mu_p          (factors other than 1 refused)
 *   l3        l^3 kn_p    e_p                    mu_p          (constant absolute overlap)
 *   l2        l   kn_p    e_p                    mu_p          (constant relative overlap)
 *   sds       l^3 kn_p    e_p^sqrt(l^3)          mu_p          (simplified dissipation scaling)
 *   sds-fric  l^3 kn_p    e_p^sqrt(l^3)          mu_p/sqrt(l)  (SDS + Cai-Zhao friction)
 *
 * Damping follows from the restitution coefficient and the effective mass of the actual pair:
 *   gamma_n = 2 zeta(e) sqrt(m_eff kn),  gamma_t = 2 zeta(e) sqrt(m_eff kt),
 *   zeta(e) = |ln e| / sqrt(pi^2 + ln^2 e).
 * For same-factor grains of regular mass this reproduces the paper's gamma scalings
 * (l^3 gamma_p for l3, l^2 gamma_p for l2; for SDS the ratio gamma_t/gamma_n is kept).
 * A contact of different factors uses the arithmetic mean of the two same-factor sets
 * (kn, kt, mu) and, for its damping, one of two mixing rules:
 *   restitution  the mean e; the damping follows from it and the actual m_eff;
 *   params       the mean of the two same-factor dampings gamma_a, gamma_b themselves (the
 *                paper, 3.2), each of a same-factor pair of regular masses m_a, m_b.
 * A wall contact uses the entity's own same-factor set.
 * SDS restitution e_p^(l^1.5) is kept above E_MIN (no underflow to 0 for large factors).
 */
#ifndef MCG_CG_SCALING_H
#define MCG_CG_SCALING_H

#include <cmath>
#include <cstring>

namespace mcg {

enum class Scaling { Off = 0, L2, L3, SDS, SDSFric };
enum class Mixing { Restitution = 0, Params };

/* smallest restitution a scaled set may have: e_p^(l^1.5) underflows to 0 for large l
   (e_p 0.8, l 32: 1e-41), and zeta(0) is 0/0 */
constexpr double E_MIN = 1e-6;

/* the one list of the scaling laws and their keywords: the parser, the names in messages,
   the contact models' 'scaling' setting and the tests all iterate it */
struct ScalingLaw {
  Scaling law;
  const char *name;
};
constexpr ScalingLaw SCALING_LAWS[] = {
    {Scaling::Off, "off"}, {Scaling::L2, "l2"}, {Scaling::L3, "l3"}, {Scaling::SDS, "sds"}, {Scaling::SDSFric, "sds-fric"}};
constexpr int N_SCALING_LAWS = sizeof(SCALING_LAWS) / sizeof(SCALING_LAWS[0]);

inline bool parse_scaling(const char *name, Scaling &s)
{
  if (!name) return false;
  for (const ScalingLaw &k : SCALING_LAWS)
    if (!std::strcmp(name, k.name)) {
      s = k.law;
      return true;
    }
  return false;
}

inline const char *scaling_name(Scaling s)
{
  for (const ScalingLaw &k : SCALING_LAWS)
    if (k.law == s) return k.name;
  return "?";
}

/* the parameter set of one contact (per type pair, per factor pair) */
struct ContactParams {
  double kn = 0.0;  // normal stiffness [N/m]
  double kt = 0.0;  // tangential stiffness [N/m]
  double e = 1.0;   // restitution coefficient, in (0, 1]
  double mu = 0.0;  // Coulomb friction coefficient
};

/* zeta(e) = |ln e| / sqrt(pi^2 + ln^2 e): damping ratio of a linear spring-dashpot with
   restitution e (e = exp(-pi zeta / sqrt(1 - zeta^2))) */
inline double damping_ratio(double e)
{
  if (e >= 1.0) return 0.0;
  const double le = std::log(e);
  return -le / std::sqrt(M_PI * M_PI + le * le);
}

/* restitution of a linear spring-dashpot with damping ratio zeta < 1 */
inline double restitution_from_ratio(double zeta)
{
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}

inline double gamma_from_restitution(double k, double meff, double e)
{
  return 2.0 * damping_ratio(e) * std::sqrt(meff * k);
}

/* duration of a linear spring-dashpot contact (no force limit) */
inline double collision_time(double kn, double meff, double e)
{
  const double z = damping_ratio(e);
  return M_PI / (std::sqrt(kn / meff) * std::sqrt(1.0 - z * z));
}

/* pi sqrt(m_eff / kn): the contact duration without damping, an upper bound of the step's
   resolution need (damping lengthens the contact) */
inline double undamped_collision_time(double kn, double meff) { return M_PI * std::sqrt(meff / kn); }

/* peak overlap of a head-on linear spring-dashpot impact at approach speed v */
inline double max_overlap(double kn, double meff, double e, double v)
{
  const double w0 = std::sqrt(kn / meff);
  const double z = damping_ratio(e);
  if (z <= 0.0) return v / w0;
  const double wd = w0 * std::sqrt(1.0 - z * z);
  const double tpk = std::atan2(std::sqrt(1.0 - z * z), z) / wd;  // zero of the overlap rate
  return v / wd * std::exp(-z * w0 * tpk) * std::sin(wd * tpk);
}

/* the same-factor parameter set of two entities with factor l (l >= 1) */
inline ContactParams same_factor(const ContactParams &p, double l, Scaling s)
{
  ContactParams g = p;
  const double l3 = l * l * l;
  switch (s) {
    case Scaling::Off:
      break;
    case Scaling::L2:
      g.kn = l * p.kn; g.kt = l * p.kt;
      break;
    case Scaling::L3:
      g.kn = l3 * p.kn; g.kt = l3 * p.kt;
      break;
    case Scaling::SDS:
    case Scaling::SDSFric:
      g.kn = l3 * p.kn; g.kt = l3 * p.kt;
      g.e = std::max(E_MIN, std::pow(p.e, std::sqrt(l3)));
      if (s == Scaling::SDSFric) g.mu = p.mu / std::sqrt(l);
      break;
  }
  return g;
}

/* parameters of a contact between factors la and lb: mean of the two same-factor sets */
inline ContactParams mixed_factor(const ContactParams &p, double la, double lb, Scaling s)
{
  if (la == lb) return same_factor(p, la, s);
  const ContactParams a = same_factor(p, la, s), b = same_factor(p, lb, s);
  ContactParams m;
  m.kn = 0.5 * (a.kn + b.kn);
  m.kt = 0.5 * (a.kt + b.kt);
  m.e = 0.5 * (a.e + b.e);
  m.mu = 0.5 * (a.mu + b.mu);
  return m;
}

/* What a contact evaluates per step, precomputed per (type pair, factor pair):
   gamma_n = cn * sqrt(m_eff), gamma_t = ct * sqrt(m_eff). */
struct ContactCoeffs {
  double kn, kt, mu, cn, ct;
};

inline ContactCoeffs coeffs(const ContactParams &c)
{
  const double z2 = 2.0 * damping_ratio(c.e);
  return ContactCoeffs{c.kn, c.kt, c.mu, z2 * std::sqrt(c.kn), z2 * std::sqrt(c.kt)};
}

/* coefficients of a contact between factors la and lb under a mixing rule. ma, mb: regular
   masses of the two entities (params mixing; <= 0: unknown, then the restitution rule). With
   params, gamma = (gamma_a + gamma_b) / 2 exactly for a pair of regular masses. */
inline ContactCoeffs mixed_coeffs(const ContactParams &p, double la, double lb, Scaling s, Mixing mix, double ma,
                                  double mb)
{
  ContactCoeffs c = coeffs(mixed_factor(p, la, lb, s));
  if (mix != Mixing::Params || la == lb || !(ma > 0.0) || !(mb > 0.0)) return c;
  const ContactParams a = same_factor(p, la, s), b = same_factor(p, lb, s);
  const double gna = gamma_from_restitution(a.kn, 0.5 * ma, a.e), gnb = gamma_from_restitution(b.kn, 0.5 * mb, b.e);
  const double gta = gamma_from_restitution(a.kt, 0.5 * ma, a.e), gtb = gamma_from_restitution(b.kt, 0.5 * mb, b.e);
  const double sqrt_meff = std::sqrt(ma * mb / (ma + mb));
  c.cn = 0.5 * (gna + gnb) / sqrt_meff;
  c.ct = 0.5 * (gta + gtb) / sqrt_meff;
  return c;
}

/* an explicit (velocity Verlet) dashpot is unstable when gamma dt / m_eff = 2 zeta w0 dt >= 2 */
inline double dashpot_stability(double gamma, double meff, double dt) { return gamma * dt / meff; }

}  // namespace mcg

#endif
