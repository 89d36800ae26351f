/* liggghts-mcg: residence time of entities in a zone, per represented primary particle.
   GPL-2.0-or-later.

   fix ID group mcg/residence region R start t0 end t1

   Every step in [t0, t1) (simulation time, step x timestep: a run with a constant step, which
   a restart continues) an entity of the group whose centre lies in region
   R adds dt to its record, a per-atom property 'mcgRes_ID' of two columns: the mean and the
   mean square of the residence times of the primary particles it represents (see
   src-plugin/physics/residence.h). Refinement children copy it, merged grains take the
   mass-weighted mean of both columns (what the MCG zones do with an intensive property/atom), which
   keeps both moments of the per-primary distribution exact. Dump f_mcgRes_ID[1] and [2] with
   f_cgFactor to rebuild the distribution (scripts/wurster_post.py).
   Global vector: [1] mean residence time per primary so far [s], [2] primaries in the zone
   now, [3] primaries represented by the group, [4] fraction of them with a non-zero time.
*/
#ifdef FIX_CLASS

FixStyle(mcg/residence,FixMcgResidence)

#else

#ifndef LMP_FIX_MCG_RESIDENCE_H
#define LMP_FIX_MCG_RESIDENCE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixMcgResidence : public Fix {
 public:
  FixMcgResidence(class LAMMPS *, int, char **);
  ~FixMcgResidence();
  void post_create();
  int setmask();
  void init();
  void end_of_step();
  double compute_vector(int);

 private:
  char *region_id_;
  char *prop_id_;
  class Region *region_;
  // the region's bounding box when LIGGGHTS knows one (a bounded, fixed region): an entity
  // outside it is not tested against the region (most of a bed is far from a spray zone)
  bool bbox_;
  double lo_[3], hi_[3];
  bool in_region(const double *x) const;
  double t0_, t1_;
  class FixPropertyAtom *fix_rec_;
  class FixMcgFactor *factor_;
  double sums_[4];
  bigint sums_step_;
};

}  // namespace LAMMPS_NS

#endif
#endif
