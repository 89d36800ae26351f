/* liggghts-mcg: geometry-adaptive MCG.  GPL-2.0-or-later, as LIGGGHTS.

   fix ID group mcg/adapt every N constriction MESH (ladder l1 l2 ... | lmax L lmin F)
                          [region R] [width w] [refine_below Nr] [coarsen_above Nc] [search s]
                          [coarsen yes|no] [orient axes|random] [spin paper|rigid] [seed S]

   Every N steps each entity of the group (inside region R, if given) whose factor lies on the
   ladder gets its resolution number N = (s + w) / (l d_p) from its distance s to the
   constriction (the triangles of fix mesh/surface MESH, e.g. an outlet's) and the
   constriction's width w (by default the smallest extent of its bounding box that is not
   flat), and refines one ladder step where N < Nr (default 15), coarsens one step, pairwise
   as fix mcg/coarsen, where N > Nc (default 40). Nc must exceed Nr times the ladder's largest
   step (hysteresis); 'coarsen no' makes it refine only. The changes themselves are those of fix mcg/refine and fix mcg/coarsen
   (mcg_operations.h). Entities that a refinement zone would refine are never coarsened here:
   a user's zones keep priority. physics/adapt.h holds the criterion. */
#ifdef FIX_CLASS

FixStyle(mcg/adapt,FixMcgAdapt)

#else

#ifndef LMP_FIX_MCG_ADAPT_H
#define LMP_FIX_MCG_ADAPT_H

#include <memory>
#include <string>
#include <vector>

#include "adapt.h"
#include "fix_mcg_zone.h"
#include "mcg_operations.h"

namespace mcg {
class Constriction;  // constriction.h (Eigen): only the .cpp needs it
}

namespace LAMMPS_NS {

class FixMcgAdapt : public FixMcgZone {
 public:
  FixMcgAdapt(class LAMMPS *, int, char **);
  ~FixMcgAdapt();
  void init();
  void setup(int);
  double max_rad(int type);
  double compute_vector(int);  // 1: refinements, 2: coarsenings so far; 3: the width used

 protected:
  bool wants(int i) const;
  bool selects(int i);
  int apply(LIGGGHTS_MCG::Entities &e);
  const char *what() const { return "level changes"; }
  FixMcgFactor::ZoneOp op() const { return FixMcgFactor::ZoneOp::Refine; }
  void report_operations(bigint) {}  // apply() reports refinements and coarsenings apart

 private:
  mcg::AdaptDecision decide(int i);
  bool refined_by_zone(int i, double l_after);
  void read_constriction();

  std::string mesh_id_;
  mcg::Ladder ladder_;
  std::unique_ptr<mcg::Constriction> constriction_;  // read at setup
  double width_user_, width_;
  double n_refine_, n_coarsen_;
  bool coarsen_;  // 'coarsen no': refine only
  double search_;
  LIGGGHTS_MCG::RefineOptions refine_opt_;
  std::vector<class FixMcgRefine *> refiners_;
  bigint nrefined_, ncoarsened_;
};

}  // namespace LAMMPS_NS

#endif
#endif
