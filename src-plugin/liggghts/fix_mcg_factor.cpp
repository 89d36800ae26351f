/* liggghts-mcg: per-entity coarse-graining factor.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_factor.h"
#include "mcg_log.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "neighbor.h"
#include "neigh_list.h"
#include "pair.h"

#include "mcg_args.h"
#include "mcg_growth.h"

using namespace LAMMPS_NS;
using namespace FixConst;

static bool is_number(const char *s)
{
  double v;
  return mcg::parse_number(s, v);
}

// the keywords, in the order of the documentation ('extensive' takes IDs up to the next one)
static const char *const KEYWORDS[] = {"dp", "growth", "growth_rule", "growth_rate", "growth_every", "growth_spin",
                                       "growth_steps", "lost", "max_levels",
                                       "extensive"};

static bool is_keyword(const char *s)
{
  for (const char *k : KEYWORDS)
    if (strcmp(s, k) == 0) return true;
  return false;
}

static const double FACTOR_TOL = mcg::FACTOR_TOL;  // relative: D/d_p within this of 1 counts as 1

/* ---------------------------------------------------------------------- */

FixMcgFactor::FixMcgFactor(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg),
  growth_(0.0),
  growth_unit_(NULL),
  ledger_(lmp),
  n_cg_models_(0),
  pair_table_(NULL),
  nrefine_(0),
  ncoarsen_(0),
  tag_floor_(0),
  t_run_start_(0.0),
  fix_factor_(NULL),
  levels_(FACTOR_TOL),
  version_(0),
  min_mass_version_(-1),
  max_levels_(16),
  unit_only_caller_(NULL),
  level_(NULL),
  nmax_level_(0),
  tally_step_(-1),
  n_entities_(0.0),
  n_represented_(0.0),
  n_shrunk_(0.0),
  overlap_ratio_all_(0.0),
  growth_work_all_(0.0)
{
  LIGGGHTS_MCG::Growth::Settings gs;
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  if (!atom->sphere_flag || !atom->radius_flag || !atom->rmass_flag)
    error->fix_error(FLERR, this, "needs atom_style sphere (per-atom radius and mass)");
  if (igroup != 0)
    error->fix_error(FLERR, this, "must be applied to group 'all': every entity has a factor");
  // one fix holds every entity's factor (the same ID again replaces it, after read_restart)
  for (int k = 0; k < modify->nfix; ++k)
    if (strcmp(modify->fix[k]->style, style) == 0 && strcmp(modify->fix[k]->id, id) != 0) {
      char msg[300];
      snprintf(msg, sizeof msg, "fix %s mcg/factor is defined already: one fix holds every entity's factor "
               "(define it once, or with the same ID to replace it)", modify->fix[k]->id);
      error->fix_error(FLERR, this, msg);
    }

  const int ntypes = atom->ntypes;
  dp_.assign(ntypes + 1, 0.0);
  int iarg = 3;
  bool have_dp = false;
  while (iarg < narg) {
    if (const int used = gs.parse(a, arg, iarg)) {
      iarg += used;
    } else if (strcmp(arg[iarg], "dp") == 0) {
      // one value for all types, or one per type
      int n = 0;
      while (iarg + 1 + n < narg && is_number(arg[iarg + 1 + n])) ++n;
      if (n != 1 && n != ntypes) {
        char msg[200];
        snprintf(msg, sizeof msg, "keyword 'dp' expects 1 or %d (number of atom types) primary diameters, got %d", ntypes, n);
        error->fix_error(FLERR, this, msg);
      }
      for (int t = 1; t <= ntypes; ++t) {
        const char *s = arg[iarg + 1 + (n == 1 ? 0 : t - 1)];
        mcg::parse_number(s, dp_[t]);  // is_number() accepted it
        if (!(dp_[t] > 0.0)) {
          char msg[200];
          snprintf(msg, sizeof msg, "primary diameter 'dp' of type %d must be > 0, got '%s'", t, s);
          error->fix_error(FLERR, this, msg);
        }
      }
      have_dp = true;
      iarg += 1 + n;
    } else if (strcmp(arg[iarg], "lost") == 0) {
      ledger_.set_lost_is_error(a.second_of(iarg, "warn", "error"));
      iarg += 2;
    } else if (strcmp(arg[iarg], "max_levels") == 0) {
      max_levels_ = a.integer(iarg, 1, "a number of factor levels");
      if (max_levels_ > 256) {
        char msg[200];
        snprintf(msg, sizeof msg, "'max_levels' must be in 1..256, got '%s'", arg[iarg + 1]);
        error->fix_error(FLERR, this, msg);
      }
      iarg += 2;
    } else if (strcmp(arg[iarg], "extensive") == 0) {
      // IDs of fix property/atom that add up over the atoms (checked at init)
      int n = 0;
      while (iarg + 1 + n < narg && !is_keyword(arg[iarg + 1 + n])) extensive_.push_back(arg[iarg + 1 + n++]);
      if (n == 0) error->fix_error(FLERR, this, "keyword 'extensive' needs the ID of one or more fix property/atom");
      iarg += 1 + n;
    } else {
      std::string msg = std::string("unknown keyword '") + arg[iarg] + "' (known:";
      for (const char *k : KEYWORDS) msg += std::string(k == KEYWORDS[0] ? " " : ", ") + k;
      msg += ")";
      error->fix_error(FLERR, this, msg.c_str());
    }
  }
  if (!have_dp) error->fix_error(FLERR, this, "keyword 'dp' (primary particle diameter per type) is required");
  gs.finish(a);
  growth_ = gs.threshold;
  if (growth_ > 0.0) growth_unit_ = new LIGGGHTS_MCG::Growth(lmp, this, gs);

  min_mass_.assign((ntypes + 1) * max_levels_, 0.0);
  count_.assign(max_levels_, 0.0);
  represented_.assign(max_levels_, 0.0);

  // radii change while entities grow: this fix sends the ghosts their radius after a growth
  // step (one value per ghost, only while something grows) and has the lists built again at
  // the first step of a run in which something grows (setup). LIGGGHTS' rad_mass_vary_flag
  // would instead widen every forward communication of the run, idle or not.
  if (growth_ > 0.0) {
    comm_forward = 1;
    force_reneighbor = 1;
    next_reneighbor = -1;
  }

  // thermo: f_ID[1..20]; f_ID[level][1..3]
  vector_flag = 1;
  size_vector = 22;
  array_flag = 1;
  size_array_rows = max_levels_;
  size_array_cols = 3;
  global_freq = 1;
  restart_global = 1;  // the operation counters continue after read_restart
  extvector = 0;
  extarray = 0;
}

/* ---------------------------------------------------------------------- */

FixMcgFactor::~FixMcgFactor()
{
  memory->destroy(level_);
  delete growth_unit_;
}

/* ----------------------------------------------------------------------
   the factor lives in a fix property/atom 'cgFactor' (0 = not yet assigned)
------------------------------------------------------------------------- */

void FixMcgFactor::post_create()
{
  fix_factor_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("cgFactor", "property/atom", "scalar", 0, 0, style, false));
  if (!fix_factor_) {
    const char *fixarg[9] = {"cgFactor", "all", "property/atom", "cgFactor", "scalar",
                             "yes" /*restart*/, "yes" /*ghost*/, "no" /*reverse*/, "0."};
    fix_factor_ = modify->add_fix_property_atom(9, const_cast<char **>(fixarg), style);
  }
}

double *FixMcgFactor::factor() const { return fix_factor_->vector_atom; }

/* ---------------------------------------------------------------------- */

int FixMcgFactor::setmask()
{
  int mask = PRE_NEIGHBOR | PRE_EXCHANGE;
  if (growth_ > 0.0) mask |= PRE_FORCE | END_OF_STEP;
  return mask;
}

void FixMcgFactor::init()
{
  announced_.clear();  // the MCG fixes (defined after this one) announce their levels in their init
  fix_factor_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("cgFactor", "property/atom", "scalar", 0, 0, style));
  ledger_.find_outlets(this);
  inherited_ = LIGGGHTS_MCG::classify_properties(lmp, this, extensive_);
  log_inherited();
  if (growth_ > 0.0) {
    if (!force->pair || !force->pair_match("gran", 0))
      error->fix_error(FLERR, this, "'growth' needs pair_style gran");
    growth_unit_->init();
    if (!ledger_.counts_exits() && comm->me == 0) {
      char line[300];
      snprintf(line, sizeof line, "fix mcg/factor %s: a deleting fix massflow/mesh comes before it, so what it deletes "
               "is not checked for shrunk entities: define fix mcg/factor before fix massflow/mesh", id);
      error->warning(FLERR, line);
    }
    if (neighbor->delay > 0 || neighbor->every > 1 || !neighbor->dist_check)
      error->warning(FLERR, "fix mcg/factor: growth waits for re-neighbouring; 'neigh_modify delay 0 every 1 check yes' "
                            "lets shrunk entities grow without delay");
  }
}

double FixMcgFactor::snap(double l) const
{
  const int k = levels_.find(l);
  return k >= 0 ? levels_.factor(k) : l;
}

void FixMcgFactor::count_operations(ZoneOp op, bigint n)
{
  (op == ZoneOp::Refine ? nrefine_ : ncoarsen_) += n;
}

/* ----------------------------------------------------------------------
   growth (mcg_growth.cpp): after each neighbour build, the local shrunk entities and their
   neighbours; at the end of each step one growth step, then the ghosts get the new radii
------------------------------------------------------------------------- */

bool FixMcgFactor::keeps_spin() const { return growth_unit_ && growth_unit_->settings().keep_spin; }

void FixMcgFactor::setup_pre_force(int)
{
  if (!growth_unit_->active()) no_growers();
}

void FixMcgFactor::pre_force(int)
{
  if (neighbor->ago == 0 && !growth_unit_->active()) no_growers();
}

/* growth without hooke/cg or hertz/cg (the pair model restores the growers' radii after each build):
   an error as soon as something is shrunk (collective) */
void FixMcgFactor::no_growers()
{
  const bigint n = growth_unit_->count_shrunk();
  if (n > 0) {
    char msg[300];
    snprintf(msg, sizeof msg, "fix mcg/factor: %ld entities are below their regular size, but they grow only with "
             "pair_style gran model hooke/cg or hertz/cg (the pair's normal model is another)", (long)n);
    error->all(FLERR, msg);
  }
}

/* lists at the regular radii: the pair's contact model calls this as it starts computing
   forces, after every fix's pre_force (the walls' lists are built there): the atoms get their
   radii back and the growers are collected */
void FixMcgFactor::before_pair_forces()
{
  if (growth_unit_ && growth_unit_->restore()) growth_unit_->collect();
}

void FixMcgFactor::end_of_step()
{
  if (growth_unit_->restore())
    error->all(FLERR, "fix mcg/factor: the pair style computed no forces after a neighbour build (growth's lists "
                      "at the regular radii need the pair's hooke/cg or hertz/cg model to give the radii back)");
  if (!growth_unit_->step()) return;
  comm->forward_comm_fix(this);
}

int FixMcgFactor::pack_comm(int n, int *list, double *buf, int, int *)
{
  for (int k = 0; k < n; ++k) buf[k] = atom->radius[list[k]];
  return 1;  // values per atom (this LIGGGHTS' convention for forward_comm_fix)
}

void FixMcgFactor::unpack_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; ++k) atom->radius[first + k] = buf[k];
}

void FixMcgFactor::setup_pre_neighbor()
{
  refresh(true);
  if (growth_unit_) growth_unit_->inflate();
}

/* LIGGGHTS' Modify::setup() resets the property/atom values of all atoms to their defaults
   in the first run after the property was created (after setup_pre_neighbor): assign again */
void FixMcgFactor::setup(int)
{
  tally_step_ = -1;  // atoms may have been deleted or created between runs at the same step
  refresh(true);
  check_models();
  ledger_.restore_marks();
  if (growth_unit_) growth_unit_->reset_seconds();
  t_run_start_ = MPI_Wtime();
  // LIGGGHTS' setup builds the primitive walls' lists again after the forces, at the atoms'
  // radii (FixWallGran::setup): where something grows, the lists are built again at the first
  // step, before the first growth look
  if (growth_unit_ && growth_unit_->active() && growth_unit_->growers_global() > 0)
    next_reneighbor = update->ntimestep + 1;
}

/* before each exchange: the atoms outside a fixed boundary, for the lost-entity report */
void FixMcgFactor::pre_exchange()
{
  ledger_.note_leaving(fix_factor_->vector_atom);
  if (growth_ > 0.0)
    ledger_.note_exits([this](int i) { return atom->radius[i] < regular_radius(i) * (1.0 - mcg::GROWN_TOL); });
}

void FixMcgFactor::pre_neighbor()
{
  refresh(false);
  if (growth_unit_) growth_unit_->inflate();
}

/* ----------------------------------------------------------------------
   restart: refinement and coarsening counters, growth work, tag floor, the outlets' marks,
   the level-change audit (factors and radii travel with the atoms)
------------------------------------------------------------------------- */

void FixMcgFactor::write_restart(FILE *fp)
{
  // called on every rank: the outlets' marks are gathered to rank 0
  reduce_audit();  // collective
  std::vector<double> buf = {8.0, (double)nrefine_, (double)ncoarsen_, growth_unit_ ? growth_unit_->work() : 0.0,
                             (double)tag_floor_};
  ledger_.pack_marks(buf);
  // version 6: the step of the last growth look (a look grows by the steps since the last)
  buf.push_back(growth_unit_ ? (double)growth_unit_->last_look() : -1.0);
  // version 7: the level-change audit's sums and growth's share of the rotational energy
  for (const mcg::Change &c : audit_all_) {
    buf.resize(buf.size() + mcg::Change::COUNT);
    c.pack(buf.data() + buf.size() - mcg::Change::COUNT);
  }
  buf.push_back(growth_unit_ ? growth_unit_->rotational_energy_change() : 0.0);
  // version 8: what the outlets deleted, and of it still shrunk
  double ex[3];
  ledger_.exits(ex);  // collective
  buf.insert(buf.end(), ex, ex + 3);
  if (comm->me != 0) return;
  int n = (int)(buf.size() * sizeof(double));
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(buf.data(), sizeof(double), buf.size(), fp);
}

void FixMcgFactor::restart(char *buf)
{
  const double *d = (const double *)buf;
  const int version = (int)d[0];
  if (version >= 2) {
    nrefine_ = (bigint)d[1];
    ncoarsen_ = (bigint)d[2];
  }
  if (version >= 3 && growth_unit_) growth_unit_->set_work(d[3]);
  if (version >= 4) tag_floor_ = (int)d[4];  // tags of removed entities are not given again
  if (version >= 5) {
    const size_t k = ledger_.unpack_marks(d, 5);
    if (version >= 6 && growth_unit_) growth_unit_->set_last_look((bigint)d[k]);
    if (version >= 7) {
      // the sums go on from rank 0's share (every rank reads the same buffer)
      for (int op = 0; op < 2; ++op) {
        audit_[op] = mcg::Change();
        if (comm->me == 0) audit_[op].unpack(d + k + 1 + op * mcg::Change::COUNT);
      }
      if (growth_unit_) growth_unit_->set_rotational_energy_change(d[k + 1 + 2 * mcg::Change::COUNT]);
    }
    if (version >= 8) ledger_.set_exits(d + k + 2 + 2 * mcg::Change::COUNT);
  }
}

