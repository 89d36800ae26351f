/* liggghts-mcg: fluid-particle interaction of the unresolved DEM-CFD (Brandt et al. 2024,
 * sections 2.3 and 3.2), pure C++.
 *
 * Gidaspow's momentum-transfer coefficient beta [kg/(m^3 s)] (eq. 7-9):
 *   eps <= 0.8 (Ergun):   beta = 150 (1-eps)^2 mu / (eps d^2) + 1.75 (1-eps) rho |u - v| / d
 *   eps >  0.8 (Wen-Yu):  beta = 3/4 Cd eps (1-eps) rho |u - v| / d * eps^-2.65
 *   Cd = 24/Re (1 + 0.15 Re^0.687) for Re <= 1000, 0.44 above;  Re = eps rho d |u - v| / mu
 * Drag on one particle of volume V (eq. 6 of the paper, read in the CFDEM form):  F = V beta / (1-eps) (u - v).
 * Volume-based CG scaling (eq. 18-20): beta is evaluated with the primary diameter d_p and the
 * grain's velocity, and the grain's force is l^3 times the primary particle's, i.e. the same
 * expression with the grain's regular volume V_g = l^3 V_p.
 */
#ifndef MCG_DRAG_H
#define MCG_DRAG_H

#include <cmath>

namespace mcg {
namespace drag {

/* particle Reynolds number eps rho d |u - v| / mu */
inline double reynolds(double eps, double rho, double d, double urel, double mu)
{
  return eps * rho * d * urel / mu;
}

/* Schiller-Naumann drag coefficient, 0.44 above Re = 1000 */
inline double cd(double re)
{
  if (re <= 0.0) return 0.0;  // the factor Cd * |u - v| -> 24 mu / (eps rho d): see wen_yu_beta
  if (re > 1000.0) return 0.44;
  return 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
}

inline double ergun_beta(double eps, double rho, double mu, double d, double urel)
{
  const double s = 1.0 - eps;
  return 150.0 * s * s * mu / (eps * d * d) + 1.75 * s * rho * urel / d;
}

inline double wen_yu_beta(double eps, double rho, double mu, double d, double urel)
{
  const double re = reynolds(eps, rho, d, urel, mu);
  // Cd * |u - v|, continuous as urel -> 0 (Stokes limit 24 mu / (eps rho d))
  const double cd_u = re > 0.0 ? cd(re) * urel : 24.0 * mu / (eps * rho * d);
  return 0.75 * cd_u * eps * (1.0 - eps) * rho / d * std::pow(eps, -2.65);
}

/* Gidaspow: Ergun for eps <= 0.8, Wen-Yu above */
inline double gidaspow_beta(double eps, double rho, double mu, double d, double urel)
{
  return eps <= 0.8 ? ergun_beta(eps, rho, mu, d, urel) : wen_yu_beta(eps, rho, mu, d, urel);
}

/* coefficient K of the drag F = K (u - v) on a grain of regular volume Vg [m^3] whose primary
   particle has the diameter dp: K = Vg beta(dp) / (1 - eps) [kg/s] */
inline double grain_drag_coefficient(double Vg, double eps, double rho, double mu, double dp, double urel)
{
  const double s = 1.0 - eps;
  if (s <= 0.0) {
    // a vanishing solid fraction: beta / (1 - eps) stays finite (Wen-Yu's (1-eps) cancels)
    const double re = reynolds(1.0, rho, dp, urel, mu);
    const double cd_u = re > 0.0 ? cd(re) * urel : 24.0 * mu / (rho * dp);
    return Vg * 0.75 * cd_u * rho / dp;
  }
  return Vg * gidaspow_beta(eps, rho, mu, dp, urel) / s;
}

/* Di Felice (1994): the drag on one sphere of diameter d in a suspension of void fraction
   eps, F = 1/8 Cd rho pi d^2 eps^(2 - chi) |u - v| (u - v), with
   Cd = (0.63 + 4.8 / sqrt(Re))^2 and chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),
   Re = eps rho d |u - v| / mu (the CFDEM form). Returns the coefficient K of F = K (u - v)
   of one sphere [kg/s], finite as |u - v| -> 0 (Cd |u - v| -> 23.04 mu / (eps rho d)). */
inline double difelice_chi(double re)
{
  if (re <= 0.0) return 3.7;  // log10 Re -> -inf
  const double a = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * a * a);
}

inline double difelice_sphere_K(double eps, double rho, double mu, double d, double urel)
{
  const double re = reynolds(eps, rho, d, urel, mu);
  double cd_u;  // Cd |u - v|
  if (re > 0.0) {
    const double c = 0.63 + 4.8 / std::sqrt(re);
    cd_u = c * c * urel;
  } else
    cd_u = 23.04 * mu / (eps * rho * d);  // (4.8)^2 / Re * urel at Re -> 0
  return 0.125 * cd_u * rho * M_PI * d * d * std::pow(eps, 2.0 - difelice_chi(re));
}

/* the Di Felice coefficient of a grain of regular volume Vg whose primary particle has the
   diameter dp: volume-based CG scaling, Vg / Vp primary particles' worth */
inline double difelice_grain_K(double Vg, double eps, double rho, double mu, double dp, double urel)
{
  const double Vp = M_PI / 6.0 * dp * dp * dp;
  return Vg / Vp * difelice_sphere_K(eps, rho, mu, dp, urel);
}

/* Ergun's pressure gradient through a fixed bed of porosity eps at superficial velocity U */
inline double ergun_pressure_gradient(double eps, double rho, double mu, double d, double U)
{
  const double s = 1.0 - eps;
  return 150.0 * s * s * mu * U / (eps * eps * eps * d * d) + 1.75 * s * rho * U * U / (eps * eps * eps * d);
}

/* terminal velocity of one sphere (density rho_p, diameter d) in an unbounded fluid (eps -> 1)
   under the Wen-Yu / Schiller-Naumann drag with buoyancy: solves
   (rho_p - rho) g = 3/4 Cd(Re) rho u^2 / d  by bisection */
inline double terminal_velocity(double rho_p, double d, double rho, double mu, double g)
{
  double lo = 0.0, hi = 1.0;
  auto excess = [&](double u) {
    const double re = reynolds(1.0, rho, d, u, mu);
    return (rho_p - rho) * g - 0.75 * cd(re) * rho * u * u / d;
  };
  while (excess(hi) > 0.0 && hi < 1e6) hi *= 2.0;
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (lo + hi);
    (excess(m) > 0.0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

}  // namespace drag
}  // namespace mcg

#endif
