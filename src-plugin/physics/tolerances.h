/* liggghts-mcg: the relative tolerances of the package, named by what they decide.
 *
 * Pure C++. Every comparison of factors, radii and cut planes that must not fail on
 * round-off uses one of these instead of a bare number.
 */
#ifndef MCG_TOLERANCES_H
#define MCG_TOLERANCES_H

namespace mcg {

// two factors l = D / d_p this close (relative) are the same level; also: l within it of 1 is 1
constexpr double FACTOR_TOL = 1e-6;
// a factor above target * (1 + TARGET_TOL) lies above a zone's target (the cbrt(2) steps
// carry round-off; the levels are far further apart)
constexpr double TARGET_TOL = 1e-9;
// a count of primaries (a sum of l^3) within this (relative) of an integer is that integer
constexpr double COUNT_SNAP_TOL = 1e-9;
// a radius below regular * (1 - GROWN_TOL) is still shrunk (growing)
constexpr double GROWN_TOL = 1e-12;
// relative round-off of a radius increment
constexpr double RADIUS_ROUNDOFF = 1e-15;
// a processor cut plane moved by less than this (fraction of the box) has not moved
constexpr double CUT_MOVE_TOL = 1e-9;

}  // namespace mcg

#endif
