/* liggghts-mcg: geometry-adaptive MCG, the criterion (no LIGGGHTS dependency).  GPL-2.0-or-later.

   An entity of factor l at distance s from a constriction of width w (an orifice, a slot, the
   gap under a draft tube) has the resolution number

       N = (s + w) / (l d_p),

   the number of its diameters between it and the far edge of the constriction. A flow is
   resolved where the entities passing a constriction are small against it: N small means the
   entity is coarse for where it is. The hopper ladders put every accurate hand-placed zone at
   N >= 12.5 where an entity is refined, every inaccurate one at 7.5-10 (validation/README.md),
   so an entity refines one ladder step when N < n_refine (15 by default) and coarsens one step
   when N > n_coarsen (40). One refinement step multiplies N by the step's factor ratio r (2
   for halving), one coarsening divides it by r: n_coarsen > r n_refine keeps an entity that
   has just changed level from changing back (hysteresis), which ladder_hysteresis_ok checks. */
#ifndef MCG_ADAPT_H
#define MCG_ADAPT_H

#include <algorithm>
#include <cmath>
#include <vector>

#include "tolerances.h"

namespace mcg {

inline double resolution_number(double s, double width, double l, double dp)
{
  return (s + width) / (l * dp);
}

/* the factor levels an adaptive run may use, coarsest first */
class Ladder {
 public:
  Ladder() {}
  explicit Ladder(std::vector<double> levels) : lv_(std::move(levels))
  {
    std::sort(lv_.begin(), lv_.end(), [](double a, double b) { return a > b; });
    lv_.erase(std::unique(lv_.begin(), lv_.end(), [](double a, double b) { return std::fabs(a - b) <= FACTOR_TOL * b; }),
              lv_.end());
  }
  /* the halving ladder lmax, lmax / 2, ..., down to lmin (lmax / lmin a power of two) */
  static Ladder halving(double lmax, double lmin)
  {
    std::vector<double> v;
    for (double l = lmax; l >= lmin * (1.0 - FACTOR_TOL); l *= 0.5) v.push_back(l);
    return Ladder(v);
  }
  int size() const { return (int)lv_.size(); }
  double level(int k) const { return lv_[k]; }
  double coarsest() const { return lv_.front(); }
  double finest() const { return lv_.back(); }
  bool contains(double l) const { return l >= finest() * (1.0 - FACTOR_TOL) && l <= coarsest() * (1.0 + FACTOR_TOL); }
  bool is_level(double l) const
  {
    for (double x : lv_)
      if (std::fabs(l - x) <= FACTOR_TOL * x) return true;
    return false;
  }
  /* the next ladder level below l (0: none) */
  double finer(double l) const
  {
    for (double x : lv_)
      if (x < l * (1.0 - FACTOR_TOL)) return x;
    return 0.0;
  }
  /* the next ladder level above l (0: none) */
  double coarser(double l) const
  {
    for (auto it = lv_.rbegin(); it != lv_.rend(); ++it)
      if (*it > l * (1.0 + FACTOR_TOL)) return *it;
    return 0.0;
  }
  /* the largest ratio between neighbouring levels (1 for a single level) */
  double largest_step() const
  {
    double r = 1.0;
    for (int k = 1; k < size(); ++k) r = std::max(r, lv_[k - 1] / lv_[k]);
    return r;
  }

 private:
  std::vector<double> lv_;
};

inline bool ladder_hysteresis_ok(const Ladder &ladder, double n_refine, double n_coarsen)
{
  return n_coarsen > ladder.largest_step() * n_refine * (1.0 + FACTOR_TOL);
}

enum class AdaptAction { Keep, Refine, Coarsen };

struct AdaptDecision {
  AdaptAction action;
  double target;  // the factor to refine or coarsen towards (a ladder level)
};

/* what an entity of factor l with resolution number n should do. An entity between ladder
   levels (a cbrt(2) intermediate of a coarsening under way) goes on to the next level up
   unless it is too coarse where it is; entities outside the ladder are left alone. */
inline AdaptDecision adapt_decision(const Ladder &ladder, double l, double n, double n_refine, double n_coarsen)
{
  if (!ladder.contains(l)) return {AdaptAction::Keep, l};
  if (n < n_refine) {
    const double f = ladder.finer(l);
    if (f > 0.0) return {AdaptAction::Refine, f};
  }
  const double c = ladder.coarser(l);
  if (c > 0.0 && (n > n_coarsen || (!ladder.is_level(l) && n >= n_refine))) return {AdaptAction::Coarsen, c};
  return {AdaptAction::Keep, l};
}

/* the distance within which an entity of factor l refines (resolution number n_refine) and
   beyond which it coarsens (n_coarsen), from the constriction's width: the criterion as
   distances, so that most entities are decided from a bound on their distance alone */
inline double refine_distance(double n_refine, double width, double l, double dp) { return n_refine * l * dp - width; }
inline double coarsen_distance(double n_coarsen, double width, double l, double dp) { return n_coarsen * l * dp - width; }

/* ---- geometry of the constriction: a set of triangles */

struct Triangle {
  double a[3], b[3], c[3];
};

namespace detail {
inline double dot3(const double *u, const double *v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
inline void sub3(const double *u, const double *v, double *w)
{
  w[0] = u[0] - v[0];
  w[1] = u[1] - v[1];
  w[2] = u[2] - v[2];
}
}  // namespace detail

/* squared distance from p to the closest point of triangle t (the closest-point regions of
   the vertices, edges and face, as in Ericson, Real-Time Collision Detection, 5.1.5) */
inline double point_triangle_distance2(const double *p, const Triangle &t)
{
  using detail::dot3;
  using detail::sub3;
  double ab[3], ac[3], ap[3], q[3];
  sub3(t.b, t.a, ab);
  sub3(t.c, t.a, ac);
  sub3(p, t.a, ap);
  auto dist2 = [&](const double *x) {
    double d[3];
    sub3(p, x, d);
    return dot3(d, d);
  };
  const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return dist2(t.a);
  double bp[3];
  sub3(p, t.b, bp);
  const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return dist2(t.b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    for (int k = 0; k < 3; ++k) q[k] = t.a[k] + v * ab[k];
    return dist2(q);
  }
  double cp[3];
  sub3(p, t.c, cp);
  const double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return dist2(t.c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    for (int k = 0; k < 3; ++k) q[k] = t.a[k] + w * ac[k];
    return dist2(q);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    for (int k = 0; k < 3; ++k) q[k] = t.b[k] + w * (t.c[k] - t.b[k]);
    return dist2(q);
  }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  for (int k = 0; k < 3; ++k) q[k] = t.a[k] + ab[k] * v + ac[k] * w;
  return dist2(q);
}

/* a constriction: its triangles, a bounding sphere (so that far entities are decided without
   visiting them) and its width */
class Constriction {
 public:
  Constriction() {}
  explicit Constriction(std::vector<Triangle> tris) : tris_(std::move(tris))
  {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Triangle &t : tris_)
      for (const double *v : {t.a, t.b, t.c})
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], v[k]);
          hi[k] = std::max(hi[k], v[k]);
        }
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      centre_[k] = 0.5 * (lo[k] + hi[k]);
      ext_[k] = tris_.empty() ? 0.0 : hi[k] - lo[k];
    }
    for (const Triangle &t : tris_)
      for (const double *v : {t.a, t.b, t.c}) {
        double d[3];
        detail::sub3(v, centre_, d);
        r2 = std::max(r2, detail::dot3(d, d));
      }
    radius_ = std::sqrt(r2);
    // each triangle's own bounding sphere (centroid, farthest vertex): distance() skips the
    // triangles that cannot hold a nearer point than the nearest found so far
    tc_.resize(tris_.size());
    for (size_t t = 0; t < tris_.size(); ++t) {
      TriSphere &q = tc_[t];
      double rr = 0.0;
      for (int k = 0; k < 3; ++k) q.c[k] = (tris_[t].a[k] + tris_[t].b[k] + tris_[t].c[k]) / 3.0;
      for (const double *v : {tris_[t].a, tris_[t].b, tris_[t].c}) {
        double d[3];
        detail::sub3(v, q.c, d);
        rr = std::max(rr, detail::dot3(d, d));
      }
      q.r = std::sqrt(rr);
    }
  }
  bool empty() const { return tris_.empty(); }
  int size() const { return (int)tris_.size(); }
  /* the smallest extent of the bounding box that is not a flat side: a slot's width, an
     orifice's diameter, the height of a band round a gap (0: a degenerate set) */
  double width() const
  {
    const double big = std::max(ext_[0], std::max(ext_[1], ext_[2]));
    double w = 0.0;
    for (int k = 0; k < 3; ++k)
      if (ext_[k] > 1e-6 * big && (w == 0.0 || ext_[k] < w)) w = ext_[k];
    return w;
  }
  /* a lower and an upper bound of the distance from p, from the bounding sphere */
  void bounds(const double *p, double &lower, double &upper) const
  {
    double d[3];
    detail::sub3(p, centre_, d);
    const double r = std::sqrt(detail::dot3(d, d));
    lower = std::max(0.0, r - radius_);
    upper = r + radius_;
  }
  double distance(const double *p) const
  {
    double best2 = 1e300, best = 1e150;
    for (size_t t = 0; t < tris_.size(); ++t) {
      double d[3];
      detail::sub3(p, tc_[t].c, d);
      const double reach = best + tc_[t].r;
      if (detail::dot3(d, d) >= reach * reach) continue;  // no point of t is nearer than best
      const double d2 = point_triangle_distance2(p, tris_[t]);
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
    double c[3], r;
  };
  std::vector<TriSphere> tc_;
  double centre_[3] = {0.0, 0.0, 0.0}, ext_[3] = {0.0, 0.0, 0.0};
  double radius_ = 0.0;
};

}  // namespace mcg

#endif  // MCG_ADAPT_H
