/* liggghts-mcg: coarsening zone.  GPL-2.0-or-later, as LIGGGHTS.

   fix ID group mcg/coarsen region R target l every N [search s]

   Every N steps, entities of the group inside region R whose bundled factor cbrt(2 n) does
   not exceed l pair with their nearest available neighbour of the same factor and type
   (centre distance at most s regular diameters, default 2; the nearest periodic image), one
   pair per entity and pass, the same pairs on any number of MPI ranks. A pair becomes one grain of factor cbrt(2 n) at the position
   of its lower-tag partner, starting at that partner's diameter, with the summed mass, the
   mass-weighted velocity and w = (w1 + w2) / (2 cbrt 2); fix mcg/factor grows it.
   Entities inside a refinement zone of a lower target are left alone (refinement wins). */
#ifdef FIX_CLASS

FixStyle(mcg/coarsen,FixMcgCoarsen)

#else

#ifndef LMP_FIX_MCG_COARSEN_H
#define LMP_FIX_MCG_COARSEN_H

#include <vector>
#include "fix_mcg_zone.h"
#include "pairing.h"

namespace LAMMPS_NS {

class FixMcgCoarsen : public FixMcgZone {
 public:
  FixMcgCoarsen(class LAMMPS *, int, char **);
  void init();

 protected:
  bool wants(int i) const;
  bool acts_on_factor(double l) const;
  int apply(LIGGGHTS_MCG::Entities &e);
  const char *what() const { return "coarsening"; }
  FixMcgFactor::ZoneOp op() const { return FixMcgFactor::ZoneOp::Coarsen; }
  bool refined_here(int i);

  double search_;
  mcg::Placement place_;  // where a bundled grain is placed (physics/pairing.h)
  std::vector<class FixMcgRefine *> refiners_;
};

}  // namespace LAMMPS_NS

#endif
#endif
