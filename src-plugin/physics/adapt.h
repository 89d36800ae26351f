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

}  // namespace mcg

#endif  // MCG_ADAPT_H
