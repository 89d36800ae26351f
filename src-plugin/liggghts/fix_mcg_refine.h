/* liggghts-mcg: refinement zone.  GPL-2.0-or-later, as LIGGGHTS.

   fix ID group mcg/refine region R target l every N [pattern paper|touching] [orient axes|random]
                           [spin paper|rigid] [seed S]

   Every N steps, each full-size entity of the group inside region R with a factor above l is
   replaced by 8 entities of half its factor in the paper's sibling-free cubic pattern (or,
   for the cbrt(2) intermediates, by 2 or 4 of the target factor; physics/refine_pattern.h),
   with its velocity and w_child = w (l_parent / l_child) at the regular size, born shrunk
   inside its sphere and grown by fix mcg/factor. Repeats in later checks until the target is
   reached; never finer than the target. 'pattern touching' keeps the earlier pattern whose
   children touch each other (for comparison only). 'orient random' turns each parent's pattern
   by a uniform random rotation, a function of (S, the parent's tag, the step).

   At every re-neighbouring (entities move less than half the skin in between) the zone also
   looks for entities that left it above its target since the last one (entered after a pass
   and out again before the next): the count is its vector's second element. */
#ifdef FIX_CLASS

FixStyle(mcg/refine,FixMcgRefine)

#else

#ifndef LMP_FIX_MCG_REFINE_H
#define LMP_FIX_MCG_REFINE_H

#include "fix_mcg_zone.h"

namespace LAMMPS_NS {

class FixMcgRefine : public FixMcgZone {
 public:
  FixMcgRefine(class LAMMPS *, int, char **);
  double max_rad(int) { return 0.0; }  // children are smaller than their parent
  int setmask();
  void pre_neighbor();
  double compute_vector(int);  // 1: refinements so far, 2: entities that left it unrefined
  void post_run();

 protected:
  bool wants(int i) const;
  bool acts_on_factor(double l) const;
  int apply(LIGGGHTS_MCG::Entities &e);
  const char *what() const { return "refinement"; }
  FixMcgFactor::ZoneOp op() const { return FixMcgFactor::ZoneOp::Refine; }

 private:
  bool touching_;  // the earlier, touching pattern (comparison runs)
  bool random_;    // orient random: each pattern turned by its own uniform rotation
  bool rigid_;     // spin rigid: the children move as the parent's rigid body (split_spin.h)
  unsigned long long seed_;
  // tags of the group's entities seen inside the zone above the target at the last
  // re-neighbouring (all ranks hold the same list): those out of it at the next one, still
  // above the target, left it unrefined
  std::vector<int> inside_above_;
};

}  // namespace LAMMPS_NS

#endif
#endif
