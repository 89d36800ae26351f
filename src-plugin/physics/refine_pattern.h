/* liggghts-mcg: where the children of a refined grain go (Brandt et al. 2024, 3.3.2).
 *
 * Pure C++. A grain of n = l^3 primary particles and regular radius R is split into k
 * children of regular radius r (all lengths below in units of R):
 *  - k = 8 of half its factor (r = 1/2) while that is not finer than the target: the cubic
 *    pattern of the paper's Fig. 2, centres at (+-r, +-r, +-r), i.e. +-d/2 with d = 2r the
 *    child's regular diameter; start radius 1 - sqrt(3) r = (2 - sqrt 3) r (start diameter
 *    (2 - sqrt 3) d, the 3-D form of the paper's 2-D (2 - sqrt 2) d);
 *  - otherwise (n/target = 2 or 4, the cbrt(2) intermediates) k = n/n_target children of the
 *    target factor: 2 on the x axis at +-r (r = 2^(-1/3)), or 4 on a regular tetrahedron at
 *    sqrt(3/2) r from the centre (r = 2^(-2/3)); start radius 1 - (centre distance).
 * Siblings are sibling-free: every pair of children is at least 2r apart (neighbours exactly
 * 2r (1 + SIBLING_CLEARANCE)), so they never overlap, not even at full size, and nothing
 * pushes them apart while they grow. At the start every child lies inside the parent's sphere,
 * so the refinement creates no overlap with third bodies that the parent did not already
 * have. The centre of mass is the parent's centre.
 */
#ifndef MCG_REFINE_PATTERN_H
#define MCG_REFINE_PATTERN_H

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "tolerances.h"

namespace mcg {

/* children of one refinement, in units of the parent's current radius R */
struct RefinePattern {
  int k = 0;                               // number of children (0: nothing to do)
  double child_factor = 0.0;               // regular factor of every child
  double start_radius = 0.0;               // start (shrunk) radius / R
  std::vector<std::array<double, 3>> pos;  // centre offsets / R
};

/* n as an exact power of two times a reference: returns the exponent, or -1 */
inline int power_of_two_ratio(double n, double nref)
{
  const double r = n / nref;
  if (r < 1.0 - 1e-5) return -1;
  const double e = std::round(std::log2(r));
  return std::fabs(r - std::exp2(e)) <= 1e-5 * r ? (int)e : -1;  // diameters typed with 6 digits
}

/* can an entity of factor l be refined (or coarsened) to the target by halving / cbrt(2)
   steps? true when l^3 / target^3 is a power of two (either direction) */
inline bool reachable(double l, double target)
{
  const double n = l * l * l, nt = target * target * target;
  return n >= nt ? power_of_two_ratio(n, nt) >= 0 : power_of_two_ratio(nt, n) >= 0;
}

/* relative gap left between neighbouring siblings at full size: exactly touching spheres
   would overlap by a round-off of either sign */
constexpr double SIBLING_CLEARANCE = 1e-9;

/* the pattern for a grain of factor l refined toward target (l > target), in units of the
   parent's regular radius. Returns k = 0 if there is nothing to do, k = -1 if the target
   cannot be reached by halving steps */
inline RefinePattern refine_pattern(double l, double target)
{
  RefinePattern p;
  const double n = l * l * l, nt = target * target * target;
  if (n <= nt * (1.0 + TARGET_TOL)) return p;
  const int e = power_of_two_ratio(n, nt);
  if (e < 0) { p.k = -1; return p; }
  const double g = 1.0 + SIBLING_CLEARANCE;
  if (e >= 3) {
    p.k = 8;
    p.child_factor = l / 2.0;
    const double a = 0.5 * g;  // +-d/2 along each axis
    p.start_radius = 1.0 - std::sqrt(3.0) * a;
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2)
        for (int sz = -1; sz <= 1; sz += 2) p.pos.push_back({sx * a, sy * a, sz * a});
  } else if (e == 2) {
    p.k = 4;
    p.child_factor = target;
    const double r = std::cbrt(0.25);
    // tetrahedron vertices (+-c)(1,1,1)-type: edge 2 sqrt(2) c = 2 r g
    const double c = r * g / std::sqrt(2.0);
    p.start_radius = 1.0 - std::sqrt(3.0) * c;
    p.pos = {{{c, c, c}}, {{c, -c, -c}}, {{-c, c, -c}}, {{-c, -c, c}}};
  } else {  // e == 1
    p.k = 2;
    p.child_factor = target;
    const double c = std::cbrt(0.5) * g;
    p.start_radius = 1.0 - c;
    p.pos = {{{c, 0.0, 0.0}}, {{-c, 0.0, 0.0}}};
  }
  return p;
}

/* the earlier pattern, kept for comparison runs only: children touching each other at the
   start inside the parent's current sphere (8 at +-R/(1 + sqrt 3) with that start radius;
   2 on an axis with R/2; 4 on a tetrahedron with R/(1 + sqrt(3/2))). At full size siblings
   overlap, and growth has to push them apart. Units: the parent's radius. */
inline RefinePattern refine_pattern_touching(double l, double target)
{
  RefinePattern p = refine_pattern(l, target);
  if (p.k == 8) {
    const double a = 1.0 / (1.0 + std::sqrt(3.0));
    p.start_radius = a;
    for (auto &q : p.pos)
      for (double &c : q) c = c > 0 ? a : -a;
  } else if (p.k == 4) {
    const double rs = 1.0 / (1.0 + std::sqrt(1.5));
    const double c = (1.0 - rs) / std::sqrt(3.0);
    p.start_radius = rs;
    for (auto &q : p.pos)
      for (double &v : q) v = v > 0 ? c : -c;
  } else if (p.k == 2) {
    p.start_radius = 0.5;
    p.pos = {{{0.5, 0.0, 0.0}}, {{-0.5, 0.0, 0.0}}};
  }
  return p;
}

/* ---- orientation of the pattern ----
   The pattern above is laid out along the box axes. Refined in a bed, every parent then
   leaves the same axis-aligned simple-cubic cluster, and a zone full of them holds flat
   layers aligned with the walls and the floor. A rotation about the parent's centre keeps
   everything above (centre of mass, sibling distances, children inside the parent's sphere);
   a random one, different for each parent, leaves no preferred direction. */

/* splitmix64: a reproducible 64-bit hash, the same on every rank and build */
inline std::uint64_t mix64(std::uint64_t z)
{
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/* a uniform number in [0, 1) from a hash */
inline double unit_of(std::uint64_t h) { return (double)(h >> 11) * (1.0 / 9007199254740992.0); }

/* a rotation uniformly distributed over SO(3), from three uniforms in [0, 1) (Shoemake's unit
   quaternion) */
inline Eigen::Matrix3d uniform_rotation(double u1, double u2, double u3)
{
  const double TWO_PI = 6.283185307179586;
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(TWO_PI * u3), a * std::sin(TWO_PI * u2), a * std::cos(TWO_PI * u2),
                            b * std::sin(TWO_PI * u3))
      .toRotationMatrix();
}

/* the rotation for one refinement: a function of (seed, the parent's tag, the step) only,
   so that a run gives the same children on any number of ranks */
inline Eigen::Matrix3d pattern_rotation(std::uint64_t seed, std::uint64_t tag, std::uint64_t step)
{
  const std::uint64_t h0 = mix64(mix64(mix64(seed) ^ tag) ^ step);
  const std::uint64_t h1 = mix64(h0), h2 = mix64(h1);
  return uniform_rotation(unit_of(h0), unit_of(h1), unit_of(h2));
}

/* the pattern's offsets turned by a rotation */
inline void rotate_pattern(RefinePattern &p, const Eigen::Matrix3d &m)
{
  for (auto &q : p.pos) {
    const Eigen::Vector3d o = m * Eigen::Vector3d(q[0], q[1], q[2]);
    q = {o[0], o[1], o[2]};
  }
}

/* factor of the grain made by bundling two entities of factor l: cbrt(2 l^3) */
inline double bundled_factor(double l) { return std::cbrt(2.0 * l * l * l); }

}  // namespace mcg

#endif
