/* liggghts-mcg: common part of the MCG zone fixes.  GPL-2.0-or-later, as LIGGGHTS.

   fix ID group mcg/refine  region R target l every N [keyword value ...]
   fix ID group mcg/coarsen region R target l every N [keyword value ...]

   A zone is any LIGGGHTS region plus a target factor, checked every N steps. At a check
   step the zone counts its candidates (a factor test, then the region test) after the
   position update; only when some rank has one does it force a re-neighbouring, and it
   changes entities in pre_exchange, where LIGGGHTS' insertion fixes create atoms. A check
   step that finds nothing, and every other step, cost nothing more. */
#ifndef LMP_FIX_MCG_ZONE_H
#define LMP_FIX_MCG_ZONE_H

#include "fix.h"
#include "fix_mcg_factor.h"
#include <vector>

namespace LIGGGHTS_MCG {
class Entities;
}

namespace LAMMPS_NS {

class FixMcgZone : public Fix {
 public:
  // zone_keywords: 'region' and 'target' are required (the zone fixes); fix mcg/adapt
  // takes its targets from its ladder and a region only to restrict where it acts
  FixMcgZone(class LAMMPS *, int, char **, bool zone_keywords = true);
  virtual ~FixMcgZone();
  int setmask();
  virtual void init();
  void post_integrate();
  void pre_exchange();
  void setup(int);
  void post_run();
  double compute_scalar();   // entities changed by this zone so far
  void write_restart(FILE *);
  void restart(char *);
  double max_rad(int type);  // largest radius this zone can create (neighbour set-up)

  double target() const { return target_; }
  class Region *region() const { return region_; }
  bool inside(const double *x);  // in the region (everywhere without one)

 protected:
  // is local atom i one this zone would change now? (factor test only; region tested after)
  virtual bool wants(int i) const = 0;
  // can an entity of factor l be changed by this zone at all? (refine: l above the target;
  // coarsen: its bundle within the target; true for fix mcg/adapt, whose ladder decides)
  virtual bool acts_on_factor(double) const { return true; }
  // is local atom i one this fix changes at this check step? (default: wants, then the region)
  virtual bool selects(int i);
  // change the candidates of this rank; returns the number of operations done locally
  virtual int apply(LIGGGHTS_MCG::Entities &e) = 0;
  virtual const char *what() const = 0;  // "refinement" / "coarsening" (messages)
  virtual FixMcgFactor::ZoneOp op() const = 0;
  // tell fix mcg/factor what a pass did (global count; default: all of the kind op())
  virtual void report_operations(bigint all);

  void set_region(const char *id);  // keyword 'region'
  void check_levels();  // every present factor can reach the target (error otherwise)
  // local atoms an outlet (fix massflow/mesh delete_atoms yes) has marked for deletion at
  // this exchange: never refined or bundled
  void collect_marked();
  bool marked(int i) const { return !marked_.empty() && marked_[i]; }
  std::vector<char> marked_;

  class FixMcgFactor *factor_;
  class Region *region_;
  char *region_id_;
  double target_;
  int every_;
  bigint ndone_;        // operations so far (global)
  bigint nleft_;        // mcg/refine: entities that left the zone above its target (global)
  int levels_checked_;  // version of the factor levels already checked
  int iarg_;            // first argument after 'every N' (for the subclasses' keywords)
  double t_zone_, t_run_start_;  // wall time in this zone's passes; at the run's start
  bigint ndone_run_;
};

}  // namespace LAMMPS_NS

#endif
