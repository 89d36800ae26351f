/* liggghts-mcg: the constriction of geometry-adaptive MCG: a set of triangles and the distance
   of a point from it (no LIGGGHTS dependency; Eigen).  GPL-2.0-or-later.

   fix mcg/adapt reads a mesh (the orifice, the slot, the gap) into a Constriction and asks it,
   per entity, for bounds of the distance from its bounding sphere and, where those do not
   decide the criterion of adapt.h, for the distance itself. */
#ifndef MCG_CONSTRICTION_H
#define MCG_CONSTRICTION_H

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

namespace mcg {

/* one triangle of the constriction */
struct Triangle {
  Eigen::Vector3d a, b, c;
};

/* squared distance from p to the closest point of triangle t (the closest-point regions of
   the vertices, edges and face, as in Ericson, Real-Time Collision Detection, 5.1.5) */
inline double point_triangle_distance2(const Eigen::Vector3d &p, const Triangle &t)
{
  const Eigen::Vector3d ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return (p - t.a).squaredNorm();
  const Eigen::Vector3d bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return (p - t.b).squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (p - (t.a + d1 / (d1 - d3) * ab)).squaredNorm();
  const Eigen::Vector3d cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return (p - t.c).squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (p - (t.a + d2 / (d2 - d6) * ac)).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return (p - (t.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b))).squaredNorm();
  const double den = 1.0 / (va + vb + vc);
  return (p - (t.a + ab * (vb * den) + ac * (vc * den))).squaredNorm();
}

inline double point_triangle_distance2(const double *p, const Triangle &t)
{
  return point_triangle_distance2(Eigen::Vector3d(p[0], p[1], p[2]), t);
}

/* a constriction: its triangles, a bounding sphere (so that far entities are decided without
   visiting them) and its width */
class Constriction {
 public:
  Constriction() {}
  explicit Constriction(std::vector<Triangle> tris) : tris_(std::move(tris))
  {
    Eigen::AlignedBox3d box;
    for (const Triangle &t : tris_) box.extend(t.a).extend(t.b).extend(t.c);
    if (!tris_.empty()) {
      centre_ = box.center();
      ext_ = box.sizes();
    }
    double r2 = 0.0;
    for (const Triangle &t : tris_)
      for (const Eigen::Vector3d *v : {&t.a, &t.b, &t.c}) r2 = std::max(r2, (*v - centre_).squaredNorm());
    radius_ = std::sqrt(r2);
    // each triangle's own bounding sphere (centroid, farthest vertex): distance() skips the
    // triangles that cannot hold a nearer point than the nearest found so far
    tc_.resize(tris_.size());
    for (size_t k = 0; k < tris_.size(); ++k) {
      const Triangle &t = tris_[k];
      TriSphere &q = tc_[k];
      q.c = (t.a + t.b + t.c) / 3.0;
      q.r = std::sqrt(std::max({(t.a - q.c).squaredNorm(), (t.b - q.c).squaredNorm(), (t.c - q.c).squaredNorm()}));
    }
  }
  bool empty() const { return tris_.empty(); }
  int size() const { return (int)tris_.size(); }
  /* the smallest extent of the bounding box that is not a flat side: a slot's width, an
     orifice's diameter, the height of a band round a gap (0: a degenerate set) */
  double width() const
  {
    const double big = ext_.maxCoeff();
    double w = 0.0;
    for (int k = 0; k < 3; ++k)
      if (ext_[k] > 1e-6 * big && (w == 0.0 || ext_[k] < w)) w = ext_[k];
    return w;
  }
  /* a lower and an upper bound of the distance from p, from the bounding sphere */
  void bounds(const double *p, double &lower, double &upper) const
  {
    const double r = (Eigen::Map<const Eigen::Vector3d>(p) - centre_).norm();
    lower = std::max(0.0, r - radius_);
    upper = r + radius_;
  }
  double distance(const double *p) const
  {
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    double best2 = 1e300, best = 1e150;
    for (size_t t = 0; t < tris_.size(); ++t) {
      const double reach = best + tc_[t].r;
      if ((x - tc_[t].c).squaredNorm() >= reach * reach) continue;  // no point of t is nearer than best
      const double d2 = point_triangle_distance2(x, tris_[t]);
      if (d2 < best2) {
        best2 = d2;
        best = std::sqrt(d2);
      }
    }
    return best;
  }

 private:
  std::vector<Triangle> tris_;
  struct TriSphere {
    Eigen::Vector3d c;
    double r;
  };
  std::vector<TriSphere> tc_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero(), ext_ = Eigen::Vector3d::Zero();
  double radius_ = 0.0;
};

}  // namespace mcg

#endif  // MCG_CONSTRICTION_H
