/* liggghts-mcg: how a particle's volume is shared among CFD cells (void fraction), pure C++.
 *
 * Three models, all using the entity's actual (possibly shrunk) diameter d:
 *  - centre:     the whole volume pi d^3 / 6 goes to the cell holding the centre;
 *  - divided:    the sphere is cut into equal-volume parts, each represented by one sample
 *                point (a fixed pattern: the centre and points on shells), each part going to
 *                the cell holding its point;
 *  - porousCube: the particle is a cube of equal volume (edge a = d (pi/6)^(1/3)), centred on
 *                it and aligned with the axes, and each cell gets the cube's volume inside it
 *                (the paper's model, section 4.3; exact for axis-aligned hexahedral cells).
 * Each model gives weights that sum to 1: sum over cells of (1 - eps) V_cell equals the
 * particle volume whenever all parts lie in the mesh.
 */
#ifndef MCG_VOIDFRACTION_H
#define MCG_VOIDFRACTION_H

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace mcg {
namespace voidfraction {

inline double sphere_volume(double d) { return M_PI / 6.0 * d * d * d; }

/* edge of the cube with the volume of a sphere of diameter d */
inline double cube_edge(double d) { return d * std::cbrt(M_PI / 6.0); }

/* length of the overlap of [a0, a1] and [b0, b1] */
inline double overlap_1d(double a0, double a1, double b0, double b1)
{
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

/* volume of the axis-aligned cube of edge a centred at c inside the box [lo, hi] */
inline double cube_in_box(const double c[3], double a, const double lo[3], const double hi[3])
{
  double v = 1.0;
  for (int k = 0; k < 3; ++k) v *= overlap_1d(c[k] - 0.5 * a, c[k] + 0.5 * a, lo[k], hi[k]);
  return v;
}

/* the eight corners of that cube (the cells holding them are all the cells it can touch when
   it is smaller than the cells) */
inline std::array<std::array<double, 3>, 8> cube_corners(const double c[3], double a)
{
  std::array<std::array<double, 3>, 8> p;
  for (int k = 0; k < 8; ++k)
    for (int d = 0; d < 3; ++d) p[k][d] = c[d] + ((k >> d) & 1 ? 0.5 : -0.5) * a;
  return p;
}

/* the divided model's sample points, as offsets in units of the radius, with equal weights:
   the centre, then n_shell points on each of two shells at the radii that split the sphere
   into equal-volume parts (1 + 2 n_shell parts in all; n_shell = 14: 29 parts). */
inline std::vector<std::array<double, 3>> divided_offsets(int n_shell = 14)
{
  std::vector<std::array<double, 3>> pts;
  const int nparts = 1 + 2 * n_shell;
  pts.push_back({{0.0, 0.0, 0.0}});
  // shell j holds the parts (1 + j n_shell, 1 + (j+1) n_shell] of the volume: represent it at
  // the radius that halves that shell's volume
  for (int j = 0; j < 2; ++j) {
    const double v0 = (1.0 + j * n_shell) / nparts, v1 = (1.0 + (j + 1) * n_shell) / nparts;
    const double r = std::cbrt(0.5 * (v0 + v1));
    // quasi-uniform directions (Fibonacci sphere), rotated between shells
    for (int k = 0; k < n_shell; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / n_shell;
      const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = k * M_PI * (3.0 - std::sqrt(5.0)) + j * 0.5;
      pts.push_back({{r * rho * std::cos(phi), r * rho * std::sin(phi), r * z}});
    }
  }
  return pts;
}

}  // namespace voidfraction
}  // namespace mcg

#endif
