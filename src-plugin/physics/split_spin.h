/* liggghts-mcg: the motion a refined grain leaves to its children under the 'rigid' spin rule.
 *
 * Pure C++ (Eigen). The parent (mass m, radius R, velocity v, spin w) is split into the k
 * children of a RefinePattern (equal masses m/k, centres d_c = R pos_c, start radius rs). Under
 * 'rigid' the children move as one rigid body turning at w': child c gets v + w' x d_c and the
 * spin w'. w' keeps the parent's angular momentum about its centre (orbital and spin parts
 * together), L = 0.4 m R^2 w = J w' with J the children's inertia tensor about that centre,
 *     J / m = (1/k) sum_c (|d_c|^2 1 - d_c d_c^T) + 0.4 rs^2 1,
 * unless that would turn the children faster than the parent (|w'| > |w|): every child
 * touches the parent's sphere from inside (|d_c| + rs = R), so |w'| <= |w| is "no surface
 * faster than the parent's". Only the two-child split about its own axis meets that cap (its
 * J there is 0.4 rs^2, far below 0.4 R^2); it then keeps less than the parent's angular
 * momentum. The momentum is the parent's (the centres' mean is its centre), and the kinetic
 * energy never grows: with J w' = s L (s <= 1 the cap's factor) it is w'.J w' / 2 =
 * s w'.L / 2 <= |w'| |L| / 2 <= 0.4 m R^2 |w|^2 / 2, the parent's.
 */
#ifndef MCG_SPLIT_SPIN_H
#define MCG_SPLIT_SPIN_H

#include <Eigen/Dense>

#include "refine_pattern.h"

namespace mcg {

/* the children's inertia tensor about the parent's centre per parent mass, in units of R^2
   (pos in units of R, rs = start radius / R) */
inline Eigen::Matrix3d split_inertia(const RefinePattern &pat, double rs)
{
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity() * (0.4 * rs * rs);
  for (const auto &p : pat.pos) {
    const Eigen::Vector3d d(p[0], p[1], p[2]);
    J += (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()) / pat.k;
  }
  return J;
}

/* the common spin w' of the children under the rigid rule (see above) */
inline Eigen::Vector3d rigid_split_spin(const RefinePattern &pat, double rs, const Eigen::Vector3d &w)
{
  Eigen::Vector3d wc = split_inertia(pat, rs).ldlt().solve(0.4 * w);
  const double n = wc.norm(), n0 = w.norm();
  if (n > n0) wc *= n0 / n;
  return wc;
}

}  // namespace mcg

#endif
