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
#include "mcg_massflow.h"

using namespace LAMMPS_NS;
using namespace FixConst;

static bool is_number(const char *s)
{
  double v;
  return mcg::parse_number(s, v);
}

// the keywords, in the order of the documentation ('extensive' takes IDs up to the next one)
static const char *const KEYWORDS[] = {"dp", "growth", "growth_rule", "growth_rate", "growth_every", "growth_spin",
                                       "growth_steps", "growth_lists", "growth_reneighbor", "lost", "max_levels",
                                       "extensive"};

static bool is_keyword(const char *s)
{
  for (const char *k : KEYWORDS)
    if (strcmp(s, k) == 0) return true;
  return false;
}

static const double FACTOR_TOL = mcg::FACTOR_TOL;  // relative: D/d_p within this of 1 counts as 1
// relax rule: 0.1 % of the diameter per collision time, chosen on the rectangular hopper
// (validation/README.md): 1.5 % (the paper's threshold as a rate) stirred the bed (+30 %)
static const double DEFAULT_GROWTH_RATE = 0.0003;

/* ---------------------------------------------------------------------- */

FixMcgFactor::FixMcgFactor(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg),
  growth_(0.0),
  growth_unit_(NULL),
  lost_error_(true),
  expected_(-1),
  n_cg_models_(0),
  pair_table_(NULL),
  nrefine_(0),
  ncoarsen_(0),
  tag_floor_(0),
  deleted_by_outlets_(0.0),
  t_run_start_(0.0),
  growth_builds_(0),
  moved_builds_(0),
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
  bool have_rate = false;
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
    if (strcmp(arg[iarg], "dp") == 0) {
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
    } else if (strcmp(arg[iarg], "growth") == 0) {
      growth_ = a.number_in(iarg, 0.0, 0.5, "an overlap threshold (a fraction of the diameter)");
      iarg += 2;
    } else if (strcmp(arg[iarg], "growth_steps") == 0) {
      gs.steps = a.steps(iarg);
      iarg += 2;
    } else if (strcmp(arg[iarg], "growth_lists") == 0) {
      if (iarg + 1 >= narg || (strcmp(arg[iarg + 1], "regular") && strcmp(arg[iarg + 1], "skin"))) {
        char msg[200];
        snprintf(msg, sizeof msg, "keyword 'growth_lists' expects 'regular' or 'skin', got '%s'",
                 iarg + 1 < narg ? arg[iarg + 1] : "");
        error->fix_error(FLERR, this, msg);
      }
      gs.regular_lists = strcmp(arg[iarg + 1], "regular") == 0;
      iarg += 2;
    } else if (strcmp(arg[iarg], "growth_reneighbor") == 0) {
      gs.reneigh_gap = a.steps(iarg);
      iarg += 2;
    } else if (strcmp(arg[iarg], "growth_rule") == 0) {
      if (iarg + 1 >= narg || !mcg::parse_growth_rule(arg[iarg + 1], gs.rule)) {
        char msg[200];
        snprintf(msg, sizeof msg, "keyword 'growth_rule' expects 'relax', 'threshold' or 'free', got '%s'",
                 iarg + 1 < narg ? arg[iarg + 1] : "");
        error->fix_error(FLERR, this, msg);
      }
      iarg += 2;
    } else if (strcmp(arg[iarg], "growth_every") == 0) {
      gs.every = a.steps(iarg);
      iarg += 2;
    } else if (strcmp(arg[iarg], "growth_spin") == 0) {
      if (iarg + 1 >= narg || (strcmp(arg[iarg + 1], "keep") && strcmp(arg[iarg + 1], "omega"))) {
        char msg[200];
        snprintf(msg, sizeof msg, "keyword 'growth_spin' expects 'keep' or 'omega', got '%s'", iarg + 1 < narg ? arg[iarg + 1] : "");
        error->fix_error(FLERR, this, msg);
      }
      gs.keep_spin = strcmp(arg[iarg + 1], "keep") == 0;
      iarg += 2;
    } else if (strcmp(arg[iarg], "growth_rate") == 0) {
      gs.rate = a.number_in(iarg, 0.0, 1.0, "a fraction of the diameter per collision time", true);
      have_rate = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "lost") == 0) {
      if (iarg + 1 >= narg || (strcmp(arg[iarg + 1], "warn") && strcmp(arg[iarg + 1], "error")))
        error->fix_error(FLERR, this, "keyword 'lost' expects 'warn' or 'error'");
      lost_error_ = strcmp(arg[iarg + 1], "error") == 0;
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
  if (growth_ > 0.0) {
    gs.threshold = growth_;
    if (!have_rate) gs.rate = DEFAULT_GROWTH_RATE;
    if (gs.rule == mcg::GrowthRule::Threshold) gs.rate = -1.0;
    growth_unit_ = new LIGGGHTS_MCG::Growth(lmp, this, gs);
  } else if (have_rate || gs.steps > 1) {
    error->fix_error(FLERR, this, "'growth_rate' and 'growth_steps' need 'growth <threshold>'");
  }

  min_mass_.assign((ntypes + 1) * max_levels_, 0.0);
  count_.assign(max_levels_, 0.0);
  represented_.assign(max_levels_, 0.0);

  // radii change while entities grow: this fix sends the ghosts their radius after a growth
  // step (one value per ghost, only while something grows) and forces a re-neighbouring when
  // growth has used up the skin. LIGGGHTS' rad_mass_vary_flag would instead widen every
  // forward communication of the run, idle or not.
  if (growth_ > 0.0) {
    comm_forward = 1;
    force_reneighbor = 1;
    next_reneighbor = -1;
  }

  // thermo: f_ID[1..10]; f_ID[level][1..3]
  vector_flag = 1;
  size_vector = 17;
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
  if (growth_ > 0.0) mask |= PRE_FORCE | POST_INTEGRATE | END_OF_STEP;
  return mask;
}

void FixMcgFactor::init()
{
  announced_.clear();  // the MCG fixes (defined after this one) announce their levels in their init
  fix_factor_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("cgFactor", "property/atom", "scalar", 0, 0, style));
  outlets_.clear();
  for (FixMassflowMesh *f : LIGGGHTS_MCG::MassflowView::all(modify))
    if (LIGGGHTS_MCG::MassflowView::deletes(f)) outlets_.push_back(f);
  inherited_ = LIGGGHTS_MCG::classify_properties(lmp, this, extensive_);
  log_inherited();
  if (growth_ > 0.0) {
    if (!force->pair || !force->pair_match("gran", 0))
      error->fix_error(FLERR, this, "'growth' needs pair_style gran");
    growth_unit_->init();
    // said once per run where the lists cannot be built at the regular radii
    if (comm->me == 0 && !growth_unit_->lists_note().empty()) {
      const std::string line = std::string("mcg/factor ") + id + ": " + growth_unit_->lists_note();
      mcg_log_line(screen, logfile, line.c_str());
    }
    if (neighbor->delay > 0 || neighbor->every > 1 || !neighbor->dist_check)
      error->warning(FLERR, "fix mcg/factor: growth waits for re-neighbouring; 'neigh_modify delay 0 every 1 check yes' "
                            "lets shrunk entities grow without delay");
  }
}

/* where zones create entities, the log says once how each property is inherited (again
   when that changes between runs) */
void FixMcgFactor::log_inherited()
{
  if (!modify->find_fix_style("mcg/refine", 0) && !modify->find_fix_style("mcg/coarsen", 0) &&
      !modify->find_fix_style("mcg/adapt", 0))
    return;
  std::string line = "mcg/factor: new entities inherit fix property/atom";
  const mcg::Inherit kinds[4] = {mcg::Inherit::Intensive, mcg::Inherit::Extensive, mcg::Inherit::State,
                                 mcg::Inherit::Reset};
  bool any = false;
  for (mcg::Inherit k : kinds) {
    std::string ids;
    for (const LIGGGHTS_MCG::InheritedProperty &q : inherited_)
      if (q.rule == k) ids += std::string(" ") + q.fix->id;
    if (ids.empty()) continue;
    line += std::string(any ? ";" : "") + " " + mcg::inherit_name(k) + ":" + ids;
    any = true;
  }
  if (!any) line += " (none)";
  if (line == inherited_logged_) return;
  inherited_logged_ = line;
  if (comm->me == 0) mcg_log_line(screen, logfile, line.c_str());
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
  if (!growth_unit_->regular_lists()) growth_unit_->collect();
}

void FixMcgFactor::pre_force(int)
{
  if (neighbor->ago == 0 && !growth_unit_->regular_lists()) growth_unit_->collect();
}

/* lists at the regular radii: the pair's contact model calls this as it starts computing
   forces, after every fix's pre_force (the walls' lists are built there): the atoms get their
   radii back and the growers are collected */
void FixMcgFactor::before_pair_forces()
{
  if (growth_unit_ && growth_unit_->restore()) growth_unit_->collect();
}

/* growth_lists skin only (at the regular radii nothing can outgrow the lists): after the
   move, before LIGGGHTS decides on a build: a grower's lists hold while its growth
   plus displacement since the build stays within half the skin (a look caps its growth there,
   but it moves on between looks); past it, the lists are built at this step */
void FixMcgFactor::post_integrate()
{
  if (!growth_unit_->regular_lists() && growth_unit_->past_skin()) {
    next_reneighbor = update->ntimestep;
    ++growth_builds_;
    ++moved_builds_;
  }
}

void FixMcgFactor::end_of_step()
{
  if (growth_unit_->restore())
    error->all(FLERR, "fix mcg/factor: the pair style computed no forces after a neighbour build (the lists "
                      "at the regular radii need it): use 'growth_lists skin'");
  bool reneighbor = false;
  if (!growth_unit_->step(&reneighbor)) return;
  if (reneighbor) {
    next_reneighbor = update->ntimestep + 1;
    ++growth_builds_;  // the same on every rank (step() decides collectively)
  }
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
  restore_marks();
  if (growth_unit_) growth_unit_->reset_seconds();
  t_run_start_ = MPI_Wtime();
  growth_builds_ = moved_builds_ = 0;
  // LIGGGHTS' setup builds the primitive walls' lists again after the forces, at the atoms'
  // radii (FixWallGran::setup): where something grows, the lists are built again at the first
  // step, before the first growth look
  if (growth_unit_ && growth_unit_->regular_lists() && growth_unit_->growers_global() > 0)
    next_reneighbor = update->ntimestep + 1;
}

/* ----------------------------------------------------------------------
   lost entities. LIGGGHTS' exchange resets atom->natoms to the atoms it kept, and its thermo
   check ignores losses by default, so this fix keeps its own count: the atoms at the run's
   setup, plus those inserted since (atoms without a factor yet), plus what the MCG zones
   created less what they removed, less what outlets deleted (fix massflow/mesh delete_atoms
   yes). Fewer atoms than that were lost. Before each exchange the atoms outside a fixed ('f')
   boundary are noted, so that the report names them.
------------------------------------------------------------------------- */

void FixMcgFactor::pre_exchange()
{
  leaving_.clear();
  // the fixed faces of the box (-inf / +inf where a face is not fixed): one pass over the atoms
  double lo[3], hi[3];
  bool any = false;
  for (int d = 0; d < 3; ++d) {
    const bool flo = !domain->periodicity[d] && domain->boundary[d][0] == 1;
    const bool fhi = !domain->periodicity[d] && domain->boundary[d][1] == 1;
    lo[d] = flo ? domain->boxlo[d] : -HUGE_VAL;
    hi[d] = fhi ? domain->boxhi[d] : HUGE_VAL;
    any = any || flo || fhi;
  }
  if (!any) return;
  const int nlocal = atom->nlocal;
  double **const x = atom->x;
  const double *const l = fix_factor_->vector_atom;
  for (int i = 0; i < nlocal && leaving_.size() < 5 * MAX_NAMED; ++i)
    if (x[i][0] < lo[0] || x[i][0] >= hi[0] || x[i][1] < lo[1] || x[i][1] >= hi[1] || x[i][2] < lo[2] ||
        x[i][2] >= hi[2]) {
      const double rec[5] = {(double)atom->tag[i], x[i][0], x[i][1], x[i][2], l[i]};
      leaving_.insert(leaving_.end(), rec, rec + 5);
    }
}

/* atoms deleted by outlets so far (read without compute_vector(), which would restart the
   outlet's rate window) */
double FixMcgFactor::outlet_deletions() const
{
  double deleted = 0.0;
  for (FixMassflowMesh *f : outlets_) deleted += LIGGGHTS_MCG::MassflowView::deleted(f);
  return deleted;
}

void FixMcgFactor::check_lost(bool setup, bigint inserted, bigint present)
{
  const double deleted = outlet_deletions();
  if (setup || expected_ < 0) {
    expected_ = present;
    deleted_by_outlets_ = deleted;
    leaving_.clear();
    return;
  }
  expected_ += inserted + created_ - (bigint)(deleted - deleted_by_outlets_ + 0.5);
  created_ = 0;
  deleted_by_outlets_ = deleted;
  const bigint lost = expected_ - present;
  expected_ = present;
  if (lost <= 0) {
    leaving_.clear();
    return;
  }
  // the entities noted outside a fixed boundary before the exchange, from all ranks
  std::vector<double> mine(leaving_);
  mine.resize(5 * MAX_NAMED, -1.0);
  std::vector<double> all((size_t)5 * MAX_NAMED * comm->nprocs);
  MPI_Allgather(mine.data(), 5 * MAX_NAMED, MPI_DOUBLE, all.data(), 5 * MAX_NAMED, MPI_DOUBLE, world);
  leaving_.clear();
  char msg[1024];
  int m = snprintf(msg, sizeof msg, "Fix mcg/factor: %ld entit%s lost (left the domain through a fixed boundary, or "
                   "deleted by a fix other than massflow/mesh) by step %ld", (long)lost, lost == 1 ? "y" : "ies",
                   (long)update->ntimestep);
  int named = 0;
  for (size_t k = 0; k + 4 < all.size() && named < MAX_NAMED; k += 5) {
    if (all[k] < 0.0) continue;
    m += snprintf(msg + m, sizeof msg - m, "%s id %ld at (%g, %g, %g), factor %g", named ? ";" : ":", (long)all[k],
                  all[k + 1], all[k + 2], all[k + 3], all[k + 4]);
    if (m >= (int)sizeof msg) break;
    ++named;
  }
  if (lost_error_) error->all(FLERR, msg);
  if (comm->me == 0) error->warning(FLERR, msg);
}

void FixMcgFactor::post_run()
{
  if (growth_ <= 0.0) return;
  const double total = MPI_Wtime() - t_run_start_;
  // the slowest rank's collecting and growing times (each its own maximum)
  const double tc = growth_unit_->collect_seconds();
  double tl[2] = {tc, growth_unit_->seconds() - tc}, tm[2] = {0.0, 0.0};
  const double w = growth_unit_->work();
  MPI_Allreduce(tl, tm, 2, MPI_DOUBLE, MPI_MAX, world);
  const double t[2] = {tm[0] + tm[1], tm[0]};
  if (comm->me == 0 && total > 0.0) {
    char line[500];
    snprintf(line, sizeof line, "mcg/factor %s: growth rule %s, %.3g s in growth (%.2f%% of the run: %.2f%% collecting "
             "growers' neighbours at the builds, %.2f%% growing), work done by growth %.4g J; %ld refinements, %ld "
             "coarsenings so far; ",
             id, mcg::growth_rule_name(growth_unit_->settings().rule), t[0], 100.0 * t[0] / total,
             100.0 * t[1] / total, 100.0 * (t[0] - t[1]) / total, w, (long)nrefine_, (long)ncoarsen_);
    const size_t n = strlen(line);
    if (growth_unit_->regular_lists())
      snprintf(line + n, sizeof line - n, "neighbour lists built at the growers' regular radii");
    else
      snprintf(line + n, sizeof line - n, "growth asked for %ld neighbour builds in this run (%ld for growers moved "
               "past their skin)", (long)growth_builds_, (long)moved_builds_);
    mcg_log_line(screen, logfile, line);
  }
  reduce_audit();  // collective
  if (comm->me == 0)
    for (int k = 0; k < 2; ++k) {
      if (audit_all_[k].events == 0) continue;
      char line[600];
      audit_line(k == 0 ? "refinements" : "coarsenings", audit_all_[k], line, sizeof line);
      mcg_log_line(screen, logfile, line);
    }
  if (comm->me == 0 && (audit_all_[0].events > 0 || audit_all_[1].events > 0)) {
    char line[300];
    snprintf(line, sizeof line, "mcg/factor %s: growth so far changed the growers' rotational energy by %.4g J and "
             "did %.4g J of work on their contacts", id, growth_unit_->rotational_energy_change(), growth_unit_->work());
    mcg_log_line(screen, logfile, line);
  }
}

/* the audit's sums over the ranks (collective) */
void FixMcgFactor::reduce_audit()
{
  double al[2 * mcg::Change::COUNT], ag[2 * mcg::Change::COUNT];
  audit_[0].pack(al);
  audit_[1].pack(al + mcg::Change::COUNT);
  MPI_Allreduce(al, ag, 2 * mcg::Change::COUNT, MPI_DOUBLE, MPI_SUM, world);
  audit_all_[0].unpack(ag);
  audit_all_[1].unpack(ag + mcg::Change::COUNT);
}

/* one line of the level-change audit: what the events so far changed, summed */
void FixMcgFactor::audit_line(const char *what, const mcg::Change &c, char *buf, size_t n) const
{
  auto norm = [](const double *a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); };
  const double L[3] = {c.angular(0), c.angular(1), c.angular(2)};
  snprintf(buf, n, "mcg/factor %s: %ld %s so far changed mass by %.3g kg, momentum by %.3g kg m/s, angular momentum "
           "by %.4g kg m^2/s (spin %.4g, orbital %.4g about each event's centre of mass), kinetic energy by %.4g J "
           "translational and %.4g J rotational",
           id, c.events, what, c.mass, norm(c.momentum), norm(L), norm(c.spin), norm(c.orbital), c.ke_trans, c.ke_rot);
}

void FixMcgFactor::pre_neighbor()
{
  refresh(false);
  if (growth_unit_) growth_unit_->inflate();
}

/* ----------------------------------------------------------------------
   after exchange and borders: give new atoms their factor, learn new levels,
   fill the level index of local and ghost atoms
------------------------------------------------------------------------- */

void FixMcgFactor::refresh(bool setup)
{
  double *const l = fix_factor_->vector_atom;
  const double *const radius = atom->radius;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;

  int nassigned = 0;
  bool bad = false;
  char msg[400] = "";
  std::vector<double> unknown;
  for (int i = 0; i < nlocal; ++i) {
    if (l[i] <= 0.0) {
      double f = 2.0 * radius[i] / dp_[type[i]];
      if (f < 1.0 - FACTOR_TOL) {
        if (!bad)
          snprintf(msg, sizeof msg,
                   "Fix mcg/factor: atom %d of type %d has diameter %g, below the primary diameter dp = %g of its "
                   "type (factor %g < 1). Check 'dp' or the insertion's size distribution.",
                   (int)atom->tag[i], type[i], 2.0 * radius[i], dp_[type[i]], f);
        bad = true;
        continue;
      }
      if (f < 1.0) f = 1.0;
      const int k = levels_.find(f);
      l[i] = k >= 0 ? levels_.factor(k) : f;  // snap to a known level
      ++nassigned;
    }
    if (levels_.find(l[i]) < 0 &&
        std::find(unknown.begin(), unknown.end(), l[i]) == unknown.end())
      unknown.push_back(l[i]);
  }
  error_all_from_any(bad, msg);

  int flags[3] = {nassigned, (int)unknown.size(), nlocal}, all[3];
  MPI_Allreduce(flags, all, 3, MPI_INT, MPI_SUM, world);
  check_lost(setup, all[0], all[2]);
  if (all[1] > 0) add_levels(unknown);
  if (all[0] > 0 || all[1] > 0) {
    // snap local atoms to the level values
    for (int i = 0; i < nlocal; ++i) l[i] = levels_.factor(levels_.find(l[i]));
    refresh_min_mass();
  } else if (setup || min_mass_version_ != version_) {
    refresh_min_mass();  // also after levels added by the zones (add_levels)
  }
  // ghosts are new after every re-neighbouring: give them the owners' factors (the factor of
  // an atom never changes, so once per re-neighbouring is enough)
  fix_factor_->do_forward_comm();

  const int nall = nlocal + atom->nghost;
  if (atom->nmax > nmax_level_) grow_level(atom->nmax);
  for (int i = 0; i < nall; ++i) {
    const int k = levels_.find(l[i]);
    if (k < 0) error->one(FLERR, "Fix mcg/factor: internal error: atom with an unknown factor level");
    level_[i] = k;
  }
}

/* ----------------------------------------------------------------------
   make factors known to all ranks (collective); the order is rank-independent
------------------------------------------------------------------------- */

void FixMcgFactor::add_levels(const std::vector<double> &local_new)
{
  int n = (int)local_new.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int total = 0;
  for (int p = 0; p < comm->nprocs; ++p) { displs[p] = total; total += counts[p]; }
  if (total == 0) return;
  std::vector<double> all(total);
  MPI_Allgatherv(const_cast<double *>(local_new.data()), n, MPI_DOUBLE, all.data(), counts.data(),
                 displs.data(), MPI_DOUBLE, world);
  const int added = levels_.insert_batch(all);
  if (added == 0) return;
  if (levels_.size() > max_levels_) {
    char msg[300];
    snprintf(msg, sizeof msg,
             "Fix mcg/factor: %d distinct CG factors present, more than max_levels = %d. A continuous size "
             "distribution gives one level per size: use a few discrete sizes, or raise max_levels.",
             levels_.size(), max_levels_);
    error->all(FLERR, msg);
  }
  if (unit_only_caller_)
    for (int k = 0; k < levels_.size(); ++k)
      if (std::fabs(levels_.factor(k) - 1.0) > FACTOR_TOL) {
        char msg[300];
        snprintf(msg, sizeof msg,
                 "%s: 'scaling off' but entities with CG factor %g are present: choose scaling l2, l3, sds or "
                 "sds-fric", unit_only_caller_, levels_.factor(k));
        error->all(FLERR, msg);
      }
  ++version_;
  check_models();
  if (comm->me == 0) {
    char line[512];
    int m = snprintf(line, sizeof line, "mcg/factor: %d factor level(s):", levels_.size());
    for (int k = 0; k < levels_.size() && m < (int)sizeof line - 16; ++k)
      m += snprintf(line + m, sizeof line - m, " %.6g", levels_.factor(k));
    mcg_log_line(screen, logfile, line);
  }
}

/* the largest factor other than 1 present must meet hooke/cg models of one law (collective) */
void FixMcgFactor::check_models()
{
  double off_unit = 0.0;
  for (int k = 0; k < levels_.size(); ++k)
    if (std::fabs(levels_.factor(k) - 1.0) > FACTOR_TOL) off_unit = std::max(off_unit, levels_.factor(k));
  LIGGGHTS_MCG::check_contact_models(lmp, laws_, off_unit);
}

/* ----------------------------------------------------------------------
   an error found on any rank, reported through error->all (which flushes and exits
   cleanly; error->one aborts and loses unflushed output)
------------------------------------------------------------------------- */

void FixMcgFactor::error_all_from_any(bool mine, const char *msg)
{
  int who = mine ? comm->me : comm->nprocs, first;
  MPI_Allreduce(&who, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == comm->nprocs) return;
  char buf[400];
  strncpy(buf, msg, sizeof buf);
  buf[sizeof buf - 1] = '\0';
  MPI_Bcast(buf, sizeof buf, MPI_CHAR, first, world);
  error->all(FLERR, buf);
}

/* ---------------------------------------------------------------------- */

void FixMcgFactor::refresh_min_mass()
{
  min_mass_version_ = version_;
  const int ntypes = atom->ntypes;
  std::vector<double> local((ntypes + 1) * max_levels_, 1e300), global(local.size());
  const double *const l = fix_factor_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int k = levels_.find(l[i]);
    double &m = local[atom->type[i] * max_levels_ + k];
    m = std::min(m, atom->rmass[i]);
  }
  MPI_Allreduce(local.data(), global.data(), (int)local.size(), MPI_DOUBLE, MPI_MIN, world);
  for (size_t k = 0; k < global.size(); ++k) min_mass_[k] = global[k] < 1e299 ? global[k] : 0.0;
}

double FixMcgFactor::min_mass(int type, int lev) const
{
  return min_mass_[type * max_levels_ + lev];
}

void FixMcgFactor::grow_level(int n)
{
  memory->destroy(level_);
  memory->create(level_, n, "mcg/factor:level");
  nmax_level_ = n;
}

/* ----------------------------------------------------------------------
   restart: refinement and coarsening counters, growth work, tag floor (factors and radii
   travel with the atoms)
------------------------------------------------------------------------- */

void FixMcgFactor::write_restart(FILE *fp)
{
  // called on every rank: the outlets' marks are gathered to rank 0
  std::vector<double> buf = {6.0, (double)nrefine_, (double)ncoarsen_, growth_unit_ ? growth_unit_->work() : 0.0,
                             (double)tag_floor_, (double)outlets_.size()};
  for (FixMassflowMesh *f : outlets_) {
    const std::vector<int> &mine = LIGGGHTS_MCG::MassflowView::marked(f);
    int n = (int)mine.size();
    std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    int total = 0;
    for (int p = 0; p < comm->nprocs; ++p) {
      displs[p] = total;
      total += counts[p];
    }
    std::vector<int> all(comm->me == 0 ? std::max(total, 1) : 1);
    MPI_Gatherv(mine.data(), n, MPI_INT, all.data(), counts.data(), displs.data(), MPI_INT, 0, world);
    const size_t len = strlen(f->id);
    buf.push_back((double)len);
    for (size_t c = 0; c < len; ++c) buf.push_back((double)(unsigned char)f->id[c]);
    buf.push_back((double)total);
    for (int k = 0; k < total && comm->me == 0; ++k) buf.push_back((double)all[k]);
  }
  // version 6: the step of the last growth look (a look grows by the steps since the last)
  buf.push_back(growth_unit_ ? (double)growth_unit_->last_look() : -1.0);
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
  restart_marks_.clear();
  if (version >= 5) {
    const int nout = (int)d[5];
    size_t k = 6;
    for (int o = 0; o < nout; ++o) {
      std::string id;
      const int len = (int)d[k++];
      for (int c = 0; c < len; ++c) id += (char)(int)d[k++];
      const int ntags = (int)d[k++];
      std::vector<int> tags(ntags);
      for (int t = 0; t < ntags; ++t) tags[t] = (int)d[k++];
      restart_marks_.push_back(std::make_pair(id, tags));
    }
    if (version >= 6 && growth_unit_) growth_unit_->set_last_look((bigint)d[k]);
  }
}

/* the atoms each deleting outlet had counted but not deleted when the restart file was
   written: handed back to it (those on this rank), so that it deletes them at its next
   exchange as the uninterrupted run does. Once, in the first run after read_restart. */
void FixMcgFactor::restore_marks()
{
  if (restart_marks_.empty()) return;
  for (const auto &m : restart_marks_) {
    FixMassflowMesh *f = nullptr;
    for (FixMassflowMesh *o : outlets_)
      if (m.first == o->id) f = o;
    if (!f) {
      if (comm->me == 0 && !m.second.empty()) {
        char msg[300];
        snprintf(msg, sizeof msg, "fix mcg/factor: the restart file holds %d atoms counted by outlet '%s' and not yet "
                 "deleted, but no deleting fix massflow/mesh of that ID is defined: they stay",
                 (int)m.second.size(), m.first.c_str());
        error->warning(FLERR, msg);
      }
      continue;
    }
    std::vector<int> &list = LIGGGHTS_MCG::MassflowView::marked_list(f);
    for (int tag : m.second) {
      const int i = atom->map(tag);
      if (i >= 0 && i < atom->nlocal && std::find(list.begin(), list.end(), tag) == list.end()) list.push_back(tag);
    }
  }
  restart_marks_.clear();
}

/* ----------------------------------------------------------------------
   thermo output
   vector: 1 entities, 2 represented primary particles (sum of l^3), 3 levels,
           4 smallest factor present, 5 largest factor present, 6 entities still shrunk,
           7 refinements so far, 8 coarsenings so far, 9 largest overlap ratio of a growing
           entity at the last step (overlap / its diameter, global maximum), 10 work done by
           growth so far [J] (elastic energy its radius increments put into contacts),
           11-13 translational and rotational kinetic energy [J] and the norm of the angular
           momentum (spin + orbital about each event's centre of mass) [kg m^2/s] that the
           refinements so far added, 14-16 the same for the coarsenings, 17 the change of the
           growers' rotational kinetic energy their growth made so far [J]
   array:  row k (one per level, in order of appearance): factor, entities, represented
------------------------------------------------------------------------- */

void FixMcgFactor::tally()
{
  if (tally_step_ == update->ntimestep) return;
  tally_step_ = update->ntimestep;
  const int nlev = levels_.size();
  std::vector<double> local(nlev, 0.0), global(nlev, 0.0);
  const double *const l = fix_factor_->vector_atom;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int k = levels_.find(l[i]);
    if (k >= 0) local[k] += 1.0;
  }
  if (nlev) MPI_Allreduce(local.data(), global.data(), nlev, MPI_DOUBLE, MPI_SUM, world);
  // shrunk entities and the largest overlap ratio of growers
  double sl[2] = {0.0, growth_unit_ ? growth_unit_->max_overlap_ratio() : 0.0}, sg[2];
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->radius[i] < regular_radius(i) * (1.0 - mcg::GROWN_TOL)) sl[0] += 1.0;
  MPI_Allreduce(&sl[0], &sg[0], 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&sl[1], &sg[1], 1, MPI_DOUBLE, MPI_MAX, world);
  n_shrunk_ = sg[0];
  growth_work_all_ = growth_unit_ ? growth_unit_->work() : 0.0;
  overlap_ratio_all_ = sg[1];
  reduce_audit();
  n_entities_ = n_represented_ = 0.0;
  std::fill(count_.begin(), count_.end(), 0.0);
  std::fill(represented_.begin(), represented_.end(), 0.0);
  for (int k = 0; k < nlev && k < max_levels_; ++k) {
    count_[k] = global[k];
    represented_[k] = global[k] * levels_.represented(k);
    n_entities_ += count_[k];
    n_represented_ += represented_[k];
  }
}

double FixMcgFactor::compute_vector(int n)
{
  tally();
  switch (n) {
    case 0: return n_entities_;
    case 1: return n_represented_;
    case 2: return levels_.size();
    case 3:
    case 4: {
      double lo = 0.0, hi = 0.0;
      bool any = false;
      for (int k = 0; k < levels_.size() && k < max_levels_; ++k) {
        if (count_[k] <= 0.0) continue;
        const double f = levels_.factor(k);
        if (!any) { lo = hi = f; any = true; }
        lo = std::min(lo, f);
        hi = std::max(hi, f);
      }
      return n == 3 ? lo : hi;
    }
    case 5: return n_shrunk_;
    case 6: return (double)nrefine_;
    case 7: return (double)ncoarsen_;
    case 8: return overlap_ratio_all_;
    case 9: return growth_work_all_;
    case 10: case 13: return audit_all_[n == 10 ? 0 : 1].ke_trans;
    case 11: case 14: return audit_all_[n == 11 ? 0 : 1].ke_rot;
    case 16: return growth_unit_ ? growth_unit_->rotational_energy_change() : 0.0;
    case 12: case 15: {
      const mcg::Change &c = audit_all_[n == 12 ? 0 : 1];
      return std::sqrt(c.angular(0) * c.angular(0) + c.angular(1) * c.angular(1) + c.angular(2) * c.angular(2));
    }
  }
  return 0.0;
}

double FixMcgFactor::compute_array(int row, int col)
{
  tally();
  if (row >= levels_.size()) return 0.0;
  switch (col) {
    case 0: return levels_.factor(row);
    case 1: return count_[row];
    case 2: return represented_[row];
  }
  return 0.0;
}
