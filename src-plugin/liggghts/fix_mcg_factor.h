/* liggghts-mcg: per-entity coarse-graining factor.  GPL-2.0-or-later, as LIGGGHTS.

   fix ID all mcg/factor dp d1 [d2 ... dN] [growth threshold] [growth_rule relax|threshold]
                         [growth_rate f] [growth_every N] [growth_spin keep|omega] [growth_steps N] [lost warn|error]
                         [max_levels M] [extensive ID1 [ID2 ...]]

   Stores the CG factor l of every entity in the per-atom property 'cgFactor' (a
   fix property/atom: ghosts, exchange, restart and dumps come with it). An entity that has
   no factor yet (inserted by any stock command) gets l = D / d_p(type) at the first
   re-neighbouring after its birth. Keeps the set of factor levels present, numbered the
   same on every rank, and a per-atom level index (local + ghost) for the contact models.
   With 'growth', entities created shrunk by the MCG zones grow back to their regular
   diameter (l dp), by the chosen growth rule (mcg_growth.h, physics/growth.h).
   At init it decides how entities created by the MCG zones inherit each fix property/atom
   (physics/inherit.h); 'extensive' names the user's properties that add up over the atoms.
*/
#ifdef FIX_CLASS

FixStyle(mcg/factor,FixMcgFactor)

#else

#ifndef LMP_FIX_MCG_FACTOR_H
#define LMP_FIX_MCG_FACTOR_H

#include "atom.h"
#include "fix.h"
#include "fix_property_atom.h"
#include "audit.h"
#include "cg_levels.h"
#include "mcg_entities.h"
#include "mcg_ledger.h"
#include "mcg_model_check.h"
#include <string>
#include <vector>

namespace LIGGGHTS_MCG {
class ContactTable;
class Growth;
}

namespace LAMMPS_NS {

class FixMcgFactor : public Fix {
 public:
  FixMcgFactor(class LAMMPS *, int, char **);
  ~FixMcgFactor();
  void post_create();
  int setmask();
  void init();
  void setup_pre_neighbor();
  void setup(int);
  void pre_neighbor();
  void setup_pre_force(int);
  void pre_force(int);
  void end_of_step();
  void pre_exchange();
  void post_run();
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);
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
  // every other fix property/atom and how new entities inherit it (decided at init)
  const std::vector<LIGGGHTS_MCG::InheritedProperty> &inherited() const { return inherited_; }

  // the regular (grown) radius of local or ghost atom i (inline: growth asks it per neighbour)
  double regular_radius(int i) const { return 0.5 * fix_factor_->vector_atom[i] * dp_[atom->type[i]]; }
  // a known level value within the tolerance of l, or l itself
  double snap(double l) const;

  bool growth_enabled() const { return growth_ > 0.0; }
  // growth keeps I omega (growth_spin keep): entities are born spinning faster by (r_reg / r)^2
  bool keeps_spin() const;
  // CG-aware pair contact models register at their init (walls do not count); the pair
  // model's coefficient table serves the growth unit (stiffness of a contact)
  void register_cg_model(bool is_wall, LIGGGHTS_MCG::ContactTable *table, mcg::Scaling law, const char *wall_id)
  {
    if (!is_wall) {
      ++n_cg_models_;
      pair_table_ = table;
      laws_.pair_registered = true;
      laws_.pair = law;
    } else if (wall_id) {
      laws_.walls[wall_id] = law;
    }
  }
  int cg_models() const { return n_cg_models_; }
  // the pair's contact model, as it starts computing forces (see mcg_growth.h, lists at the
  // regular radii)
  void before_pair_forces();
  LIGGGHTS_MCG::ContactTable *pair_table() const { return pair_table_; }
  // the highest tag given to an entity this run (tags of removed entities are not reused
  // within a step, see mcg_entities.cpp)
  int tag_floor() const { return tag_floor_; }
  void set_tag_floor(int t) { tag_floor_ = t; }
  // zone fixes report what they did (global counts)
  enum class ZoneOp { Refine, Coarsen };
  void count_operations(ZoneOp op, bigint n);
  // what each level change did to mass, momenta and kinetic energy (this rank's events;
  // physics/audit.h); summed over the ranks when reported
  void audit(ZoneOp op, const mcg::Change &c) { audit_[op == ZoneOp::Refine ? 0 : 1].accumulate(c); }
  // the MCG fixes report the net change of the atom count they made (global, collective)
  void count_entities(bigint net) { ledger_.count_created(net); }

  // factors the MCG fixes will create (zone targets, adapt's ladder ends), announced at their
  // init: the contact models check the time step for them at the start of the run
  void announce_level(double l) { announced_.push_back(l); }
  const std::vector<double> &announced_levels() const { return announced_; }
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

 public:
  // the outlets that delete atoms (fix massflow/mesh delete_atoms yes), found at init
  const std::vector<class FixMassflowMesh *> &outlets() const { return ledger_.outlets(); }

 private:

  // growth (only with the 'growth' keyword)
  double growth_;                   // overlap threshold, fraction of the current diameter
  LIGGGHTS_MCG::Growth *growth_unit_;
  LIGGGHTS_MCG::EntityLedger ledger_;  // lost entities, outlets' deletions (mcg_ledger.h)
  int n_cg_models_;
  LIGGGHTS_MCG::ContactTable *pair_table_;
  LIGGGHTS_MCG::ModelLaws laws_;
  mcg::Change audit_[2];          // refinements, coarsenings (local)
  std::vector<double> announced_;  // levels the MCG fixes will create (cleared at init)
  mcg::Change audit_all_[2];      // their sums over the ranks (reduce_audit)
  void report_exits();  // the run-end line on what the outlets deleted still shrunk (collective)
  // more than this share of the outlets' mass still shrunk, and at least this many entities: a warning
  static constexpr double EXIT_SHRUNK_WARN = 0.05;
  static constexpr double EXIT_SHRUNK_MIN = 10.0;
  void reduce_audit();
  void no_growers();  // growth without hooke/cg: an error where something is shrunk (collective)
  void audit_line(const char *what, const mcg::Change &c, char *buf, size_t n) const;  // the CG-aware models that connected, and their laws
  void check_models();            // every factor present meets a hooke/cg model, one law
  bigint nrefine_, ncoarsen_;
  int tag_floor_;
  double t_run_start_;  // wall time at the run's start

  class FixPropertyAtom *fix_factor_;
  std::vector<std::string> extensive_;  // IDs declared extensive ('extensive')
  std::vector<LIGGGHTS_MCG::InheritedProperty> inherited_;
  std::string inherited_logged_;        // the rules last written to the log
  void log_inherited();
  std::vector<double> dp_;  // per type, index 1..ntypes
  mcg::LevelSet levels_;
  int version_;
  int min_mass_version_;  // levels version of the last min_mass refresh
  int max_levels_;
  const char *unit_only_caller_;
  int *level_;
  int nmax_level_;
  std::vector<double> min_mass_;  // [type * max_levels + level]

  // thermo output, computed at most once per step
  bigint tally_step_;
  std::vector<double> count_, represented_;
  double n_entities_, n_represented_, n_shrunk_, overlap_ratio_all_, growth_work_all_;
  double exits_all_[3] = {0.0, 0.0, 0.0};  // the outlets' deletions (EntityLedger::exits)
};

}  // namespace LAMMPS_NS

#endif
#endif
