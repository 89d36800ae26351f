/* liggghts-mcg: per-entity coarse-graining factor.  GPL-2.0-or-later, as LIGGGHTS.

   fix ID all mcg/factor dp d1 [d2 ... dN] [max_levels M]

   Stores the CG factor l of every entity in the per-atom property 'cgFactor' (a
   fix property/atom: ghosts, exchange, restart and dumps come with it). An entity that has
   no factor yet (inserted by any stock command) gets l = D / d_p(type) at the first
   re-neighbouring after its birth. Keeps the set of factor levels present, numbered the
   same on every rank, and a per-atom level index (local + ghost) for the contact models.
*/
#ifdef FIX_CLASS

FixStyle(mcg/factor,FixMcgFactor)

#else

#ifndef LMP_FIX_MCG_FACTOR_H
#define LMP_FIX_MCG_FACTOR_H

#include "fix.h"
#include "cg_levels.h"
#include <vector>

namespace LAMMPS_NS {

class FixMcgFactor : public Fix {
 public:
  FixMcgFactor(class LAMMPS *, int, char **);
  ~FixMcgFactor();
  void post_create();
  int setmask();
  void init();
  void setup_pre_neighbor();
  void pre_neighbor();
  double compute_vector(int);
  double compute_array(int, int);

  // --- what the contact models and the MCG zone fixes use
  // level index of every local and ghost atom, valid from the last re-neighbouring on
  const int *level() const { return level_; }
  const mcg::LevelSet &levels() const { return levels_; }
  // bumped whenever a level is added: tables keyed by level must be rebuilt
  int levels_version() const { return version_; }
  double primary_diameter(int type) const { return dp_[type]; }
  // smallest mass of an entity of (type, level) seen at the last level update (0: none)
  double min_mass(int type, int lev) const;
  double *factor() const;  // the per-atom factor (the property's storage)
  class FixPropertyAtom *property() const { return fix_factor_; }

  // a contact model with 'scaling off' accepts factor 1 only: checked whenever levels appear
  void require_unit_factor(const char *caller) { unit_only_caller_ = caller; }

  // called by MCG fixes that create entities with known factors (pre_exchange); the
  // levels are made known on all ranks (collective)
  void add_levels(const std::vector<double> &local_new);

 private:
  void refresh(bool setup);
  void grow_level(int n);
  void refresh_min_mass();
  void tally();
  void error_all_from_any(bool mine, const char *msg);

  class FixPropertyAtom *fix_factor_;
  std::vector<double> dp_;  // per type, index 1..ntypes
  mcg::LevelSet levels_;
  int version_;
  int max_levels_;
  const char *unit_only_caller_;
  int *level_;
  int nmax_level_;
  std::vector<double> min_mass_;  // [type * max_levels + level]

  // thermo output, computed at most once per step
  bigint tally_step_;
  std::vector<double> count_, represented_;
  double n_entities_, n_represented_;
};

}  // namespace LAMMPS_NS

#endif
#endif
