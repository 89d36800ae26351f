/* liggghts-mcg: how far a shrunk entity may grow in one step (Brandt et al. 3.3.1).
 *
 * Pure C++. An entity of current radius r grows toward its regular radius r_reg in one jump,
 * limited so that its largest overlap with any neighbour or wall stays below
 * threshold * (its current diameter 2r). A neighbour that grows in the same step gets half
 * of the remaining allowance of the pair, so the two jumps together respect the bound.
 * The jump is also capped by a budget (the neighbour-list skin left), and it never shrinks.
 */
#ifndef MCG_GROWTH_H
#define MCG_GROWTH_H

#include <algorithm>

namespace mcg {

class GrowthLimit {
 public:
  GrowthLimit(double r, double r_reg, double threshold) :
    r_(r), bound_(r_reg), allow_(threshold * 2.0 * r), max_overlap_(0.0)
  {}

  /* a sphere of radius rj at centre distance dist; growing: it may grow this step too */
  void neighbour(double dist, double rj, bool growing)
  {
    const double overlap_now = r_ + rj - dist;
    max_overlap_ = std::max(max_overlap_, overlap_now);
    if (growing) {
      const double a = dist - r_ - rj + allow_;  // allowance left to the pair
      bound_ = std::min(bound_, r_ + 0.5 * a);
    } else {
      bound_ = std::min(bound_, dist - rj + allow_);
    }
  }

  /* a wall whose surface is at distance h from the centre */
  void wall(double h)
  {
    max_overlap_ = std::max(max_overlap_, r_ - h);
    bound_ = std::min(bound_, h + allow_);
  }

  /* at most `budget` more than the current radius (e.g. the neighbour-list skin left) */
  void cap(double budget) { bound_ = std::min(bound_, r_ + std::max(0.0, budget)); }

  /* the new radius: in [r, r_reg] */
  double radius() const { return std::max(r_, bound_); }

  /* largest overlap seen before growing */
  double max_overlap() const { return max_overlap_; }

 private:
  double r_, bound_, allow_, max_overlap_;
};

}  // namespace mcg

#endif
