/* liggghts-mcg: coarse-graining scaling of LIGGGHTS' simplified JKR cohesion (cohesion sjkr),
 * per entity factor.
 *
 * Pure C++ (no LIGGGHTS includes). cohesion sjkr adds to an overlapping contact the attraction
 *   F_coh = k A,  A = the area of the circle in which the two spheres intersect
 *   A = pi ((r - R_1 - R_2)(r + R_1 - R_2)(r - R_1 + R_2)(r + R_1 + R_2)) / (-4 r^2)  (centre distance r)
 *   A = pi (R^2 - r^2) (a sphere of radius R at distance r from a wall)
 * with k the cohesion energy density (J/m^3). For a small overlap delta, A = 2 pi R* delta.
 *
 * Scaling with the CG factor l: k is scaled so that the cohesive force scales as the law's
 * contact force at the law's similar state, i.e. the balance of cohesion and elasticity of
 * the primary pair is kept:
 *   law             k               F_coh at the similar overlap
 *   l2              k_p             l^2 F_p   (delta ~ l: A ~ l^2; the bed's cohesive strength,
 *                                              force over grain cross-section, is kept)
 *   l3, sds(-fric)  l^2 k_p         l^3 F_p   (delta kept: A ~ l; the Bond number F / (m g) kept)
 * i.e. k_l = k_p s(l) / l with s(l) the linear laws' stiffness factor (l or l^3). With Hertz's
 * contact the pull-off force of a pair, (2 pi^3 / 3) k^3 R*^2 / E*^2, then scales as l^2 (l2)
 * and l^3 (l3), as the elastic forces do. A contact of two factors uses the mean of the two
 * same-factor k and the pair's own geometry (as the contact laws' mixed contacts).
 */
#ifndef MCG_COHESION_SCALING_H
#define MCG_COHESION_SCALING_H

#include <cmath>

#include "cg_scaling.h"

namespace mcg {

/* the factor by which a law scales the cohesion energy density of a same-factor pair */
inline double cohesion_factor(double l, Scaling s)
{
  return (s == Scaling::L3 || s == Scaling::SDS || s == Scaling::SDSFric) ? l * l : 1.0;
}

/* the cohesion energy density of a contact of factors la, lb (the mean of the same-factor ones) */
inline double cohesion_density(double k_p, double la, double lb, Scaling s)
{
  return la == lb ? k_p * cohesion_factor(la, s) : 0.5 * k_p * (cohesion_factor(la, s) + cohesion_factor(lb, s));
}

/* the intersection area of two spheres of radii r1, r2 at centre distance r (0 apart) */
inline double sjkr_area(double r, double r1, double r2)
{
  if (r >= r1 + r2) return 0.0;
  return -M_PI / 4.0 * ((r - r1 - r2) * (r + r1 - r2) * (r - r1 + r2) * (r + r1 + r2)) / (r * r);
}

/* the pull-off force of a Hertz contact (E*, R*) with sjkr cohesion k in the small-overlap
   form A = 2 pi R* delta: the largest net attraction 2 pi k R* delta - (4/3) E* sqrt(R*) delta^1.5,
   at delta = (pi k sqrt(R*) / E*)^2 */
inline double sjkr_hertz_pull_off(double k, double Estar, double Rstar)
{
  return 2.0 * M_PI * M_PI * M_PI / 3.0 * k * k * k * Rstar * Rstar / (Estar * Estar);
}

}  // namespace mcg

#endif
