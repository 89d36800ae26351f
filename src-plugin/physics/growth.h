/* liggghts-mcg: how far a shrunk entity may grow in one step (Brandt et al. 3.3.1), and
 * what its growth does to its neighbours and its spin.
 *
 * Pure C++. An entity of current radius r grows toward its regular radius r_reg. Two rules:
 *
 *  threshold (the paper's): in one jump, as far as keeps its largest overlap with any
 *    neighbour or wall below  allow = threshold * (its current diameter 2r).  Re-inflated to
 *    the threshold every step, a grower pushes its neighbours with kn * allow over the whole
 *    growth distance: the work done on them is ~ kn allow dr per contact.
 *
 *  relax (bounded work): a grower that overlaps nothing at full size jumps to it (as the
 *    paper); otherwise it grows freely until it first touches something (no work) and beyond
 *    that by at most  rate_step  per step, a rate tied to the contact's relaxation
 *    (rate_step = allow_reg * dt / t_c, see relax_rate()); the threshold stays as a cap on the
 *    overlap. A neighbour that has to make room is then pushed at most at the speed
 *    allow_reg / t_c, slowly enough for the bed to relax, instead of with the full threshold
 *    force.
 *
 *  free (a control): grows only into free space, never into an overlap: no work at all; an
 *    entity without room stays shrunk until its neighbours move away.
 *
 * A neighbour that grows in the same step gets half of the remaining allowance of the pair,
 * so the two jumps together respect the cap. The jump is also capped by a budget (the
 * neighbour-list skin left), and it never shrinks.
 */
#ifndef MCG_GROWTH_H
#define MCG_GROWTH_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mcg {

/* a if c, else b, without a branch: whether a neighbour grows goes either way in a bed, and a
   mispredicted branch per neighbour costs more than computing both values */
inline double pick(bool c, double a, double b)
{
  std::uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const std::uint64_t m = std::uint64_t(0) - std::uint64_t(c);
  const std::uint64_t u = (ua & m) | (ub & ~m);
  double v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

enum class GrowthRule { Threshold = 0, Relax, Free };

inline bool parse_growth_rule(const char *name, GrowthRule &r)
{
  if (!name) return false;
  if (!std::strcmp(name, "threshold")) { r = GrowthRule::Threshold; return true; }
  if (!std::strcmp(name, "relax")) { r = GrowthRule::Relax; return true; }
  if (!std::strcmp(name, "free")) { r = GrowthRule::Free; return true; }
  return false;
}

inline const char *growth_rule_name(GrowthRule r)
{
  return r == GrowthRule::Relax ? "relax" : r == GrowthRule::Free ? "free" : "threshold";
}

/* radius growth per step of the relax rule for an entity in contact: fraction `rate` of its
   regular diameter per collision time t_c (of a same-level contact of regular mass) */
inline double relax_rate(double rate, double r_reg, double dt, double tc)
{
  return tc > 0.0 ? rate * 2.0 * r_reg * dt / tc : 0.0;
}

class GrowthLimit {
 public:
  /* r: current radius, r_reg: regular radius, threshold: overlap cap as a fraction of the
     current diameter; rate_step: (relax) the growth per step allowed once in contact
     (< 0: the threshold rule) */
  GrowthLimit(double r, double r_reg, double threshold, double rate_step = -1.0) :
    r_(r), r_reg_(r_reg), bound_(r_reg), touch_(r_reg), allow_(threshold * 2.0 * r), rate_step_(rate_step),
    max_overlap_(0.0), cap_(r_reg)
  {}

  /* a sphere of radius rj at centre distance dist; growing: it may grow this step too */
  void neighbour(double dist, double rj, bool growing)
  {
    const double overlap_now = r_ + rj - dist;
    max_overlap_ = std::max(max_overlap_, overlap_now);
    // growing: the pair shares the gap and the allowance left to it (half each); still: i
    // takes it all. Both computed, one kept (pick)
    bound_ = std::min(bound_, bound_of(dist, rj, growing));
    touch_ = std::min(touch_, pick(growing, r_ + 0.5 * (dist - r_ - rj), dist - rj));
  }

  /* the bound that neighbour alone sets (neighbour() takes the smallest) */
  double bound_of(double dist, double rj, bool growing) const
  {
    return pick(growing, r_ + 0.5 * ((dist - r_ - rj) + allow_), (dist - rj) + allow_);
  }

  /* what was seen already holds the entity at its radius (a contact or wall overlaps it by
     the allowance or more): it cannot grow this step, whatever else it sees (the bound is a
     minimum) */
  bool held() const { return bound_ <= r_; }

  /* a wall whose surface is at distance h from the centre */
  void wall(double h)
  {
    max_overlap_ = std::max(max_overlap_, r_ - h);
    bound_ = std::min(bound_, h + allow_);
    touch_ = std::min(touch_, h);
  }

  /* at most `budget` more than the current radius (e.g. the neighbour-list skin left) */
  void cap(double budget) { cap_ = std::min(cap_, r_ + std::max(0.0, budget)); }

  /* the new radius: in [r, r_reg] */
  double radius() const
  {
    double b = bound_;
    if (rate_step_ >= 0.0 && touch_ < r_reg_) {
      // relax: free up to the first contact, then at most rate_step beyond the larger of
      // that contact radius and the current radius
      b = std::min(b, std::max(touch_, r_) + rate_step_);
    }
    return std::max(r_, std::min(b, cap_));
  }

  /* largest overlap seen before growing */
  double max_overlap() const { return max_overlap_; }

 private:
  double r_, r_reg_, bound_, touch_, allow_, rate_step_, max_overlap_, cap_;
};

/* The reach of a look: grower i (radius r, regular r_reg) can touch neighbour j (radius rj)
   this step only within this centre distance; a growing j shares the gap, so i may take up to
   the whole of it (see neighbour()). Beyond it j changes nothing. */
inline double look_reach(double r, double r_reg, double rj, bool growing_j)
{
  return pick(growing_j, 2.0 * r_reg - r + rj, r_reg + rj);
}

/* The near list's distance: a neighbour j beyond it when the list is taken stays beyond the
   look's reach until some entity has moved by slack/2 (the pair closes by less than the slack)
   or a neighbour build: radii only grow between builds (r up to r_reg, rj up to its regular
   r_reg_j, or more if it is already above it), and a j that stops growing has the smaller
   reach. */
inline double near_reach_grower(double r, double r_reg, bool growing_j) { return growing_j ? 2.0 * r_reg - r : r_reg; }
inline double near_reach_neighbour(double rj, double r_reg_j, double slack) { return std::max(rj, r_reg_j) + slack; }
inline double near_reach(double r, double r_reg, double rj, double r_reg_j, bool growing_j, double slack)
{
  // the grower's part and the neighbour's: a selection takes the neighbour's once per atom
  return near_reach_grower(r, r_reg, growing_j) + near_reach_neighbour(rj, r_reg_j, slack);
}

/* elastic energy a radius change r -> r_new stores in one linear contact of stiffness k with
   a sphere of radius rj at centre distance dist (a wall: rj = 0, dist = the wall distance) */
inline double growth_work(double k, double r, double r_new, double rj, double dist)
{
  const double d0 = std::max(0.0, r + rj - dist), d1 = std::max(0.0, r_new + rj - dist);
  return 0.5 * k * (d1 * d1 - d0 * d0);
}

/* spin of an entity whose radius changes r -> r_new at constant mass: I omega is kept
   (I = 0.4 m r^2), so omega scales with (r / r_new)^2 */
inline double spin_scale(double r, double r_new) { return (r * r) / (r_new * r_new); }

}  // namespace mcg

#endif
