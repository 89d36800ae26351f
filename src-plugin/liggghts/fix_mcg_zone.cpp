/* liggghts-mcg: common part of the MCG zone fixes.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_zone.h"

#include <algorithm>
#include "mcg_log.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "force.h"
#include "mcg_entities.h"
#include "mcg_massflow.h"
#include "modify.h"
#include "region.h"
#include "update.h"

#include "refine_pattern.h"

#include "mcg_args.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixMcgZone::FixMcgZone(LAMMPS *lmp, int narg, char **arg, bool zone_keywords) :
  Fix(lmp, narg, arg), factor_(NULL), region_(NULL), region_id_(NULL), target_(0.0), every_(0), ndone_(0), nleft_(0),
  levels_checked_(-1), iarg_(3), t_zone_(0.0), t_run_start_(0.0), ndone_run_(0)
{
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "region") == 0) {
      set_region(a.value(iarg, "a region ID"));
      iarg += 2;
    } else if (strcmp(arg[iarg], "target") == 0) {
      target_ = a.at_least(iarg, 1.0, "a factor");
      iarg += 2;
    } else if (strcmp(arg[iarg], "every") == 0) {
      every_ = a.steps(iarg);
      iarg += 2;
    } else
      break;  // the subclass' keywords follow
  }
  if (zone_keywords) {
    if (!region_) error->fix_error(FLERR, this, "keyword 'region' is required");
    if (target_ <= 0.0) error->fix_error(FLERR, this, "keyword 'target' is required");
  } else if (target_ > 0.0) {
    error->fix_error(FLERR, this, "takes no 'target': the factors come from its ladder");
  }
  if (every_ <= 0) error->fix_error(FLERR, this, "keyword 'every' is required");
  iarg_ = iarg;

  force_reneighbor = 1;  // as the insertion fixes: atoms are created in pre_exchange
  next_reneighbor = -1;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 1;
  restart_global = 1;  // the operation counter continues after read_restart
}

FixMcgZone::~FixMcgZone() { delete[] region_id_; }

/* the zone's region, by ID (an unknown one is an error naming it) */
void FixMcgZone::set_region(const char *id)
{
  const int ir = domain->find_region(id);
  if (ir < 0) {
    char msg[200];
    snprintf(msg, sizeof msg, "unknown region '%s'", id);
    error->fix_error(FLERR, this, msg);
  }
  region_ = domain->regions[ir];
  delete[] region_id_;
  region_id_ = new char[strlen(id) + 1];
  strcpy(region_id_, id);
}

int FixMcgZone::setmask() { return POST_INTEGRATE | PRE_EXCHANGE; }

void FixMcgZone::init()
{
  if (region_id_) {
    const int ir = domain->find_region(region_id_);
    if (ir < 0) {
      char msg[200];
      snprintf(msg, sizeof msg, "region '%s' no longer exists", region_id_);
      error->fix_error(FLERR, this, msg);
    }
    region_ = domain->regions[ir];
  }
  factor_ = static_cast<FixMcgFactor *>(modify->find_fix_style("mcg/factor", 0));
  if (!factor_)
    error->fix_error(FLERR, this, "needs the per-entity CG factor: define 'fix ID all mcg/factor dp ... growth ...' first");
  if (!factor_->growth_enabled())
    error->fix_error(FLERR, this, "needs growth of shrunk entities: add 'growth <threshold>' to fix mcg/factor");
  if (factor_->cg_models() == 0)
    error->fix_error(FLERR, this, "needs a CG-aware contact model: 'model hooke/cg' or 'model hertz/cg' in pair_style gran (and the walls)");
  levels_checked_ = -1;
  if (target_ > 0.0) factor_->announce_level(target_);  // the time step is checked for it at setup
}

bool FixMcgZone::inside(const double *x)
{
  if (!region_) return true;
  double p[3] = {x[0], x[1], x[2]};
  return region_->match(p);
}

bool FixMcgZone::selects(int i) { return wants(i) && inside(atom->x[i]); }

/* every present factor must be able to reach the target by halving or cbrt(2) steps */
void FixMcgZone::check_levels()
{
  if (levels_checked_ == factor_->levels_version()) return;
  levels_checked_ = factor_->levels_version();
  const mcg::LevelSet &lev = factor_->levels();
  for (int k = 0; k < lev.size(); ++k)
    if (!mcg::reachable(lev.factor(k), target_)) {
      char msg[400];
      snprintf(msg, sizeof msg,
               "target factor %g cannot be reached from the factor %g present by halving or cbrt(2) bundling "
               "steps (l^3 ratios must be powers of two)", target_, lev.factor(k));
      error->fix_error(FLERR, this, msg);
    }
}

/* at a check step, after the positions moved: anything to do anywhere? then re-neighbour */
void FixMcgZone::setup(int)
{
  // a zone whose target no factor present can move toward does nothing: say so once a run
  const mcg::LevelSet &lev = factor_->levels();
  bool acts = lev.size() == 0;
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < lev.size(); ++k) {
    acts = acts || acts_on_factor(lev.factor(k));
    lo = k ? std::min(lo, lev.factor(k)) : lev.factor(k);
    hi = k ? std::max(hi, lev.factor(k)) : lev.factor(k);
  }
  if (!acts && comm->me == 0) {
    char msg[400];
    snprintf(msg, sizeof msg, "fix %s %s: target %g cannot %s any factor present (%g to %g): this zone does "
             "nothing unless such entities appear", id, style, target_, op() == FixMcgFactor::ZoneOp::Refine ?
             "refine" : "coarsen", lo, hi);
    error->warning(FLERR, msg);
  }
  t_zone_ = 0.0;
  ndone_run_ = 0;
  t_run_start_ = MPI_Wtime();
}

/* the cost of this zone in the run just ended, in the log */
void FixMcgZone::post_run()
{
  const double total = MPI_Wtime() - t_run_start_;
  double t = 0.0;
  MPI_Allreduce(&t_zone_, &t, 1, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0 && total > 0.0) {
    char line[300];
    snprintf(line, sizeof line, "%s %s: %ld %s in this run, %.3g s in its passes (%.2f%% of the run)",
             style, id, (long)ndone_run_, what(), t, 100.0 * t / total);
    mcg_log_line(screen, logfile, line);
  }
}

void FixMcgZone::post_integrate()
{
  const bigint step = update->ntimestep;
  if (step % every_) return;
  const double t0 = MPI_Wtime();
  check_levels();
  if (region_) region_->prematch();
  const int nlocal = atom->nlocal;
  const int *const mask = atom->mask;
  int mine = 0;
  for (int i = 0; i < nlocal && !mine; ++i)
    if ((mask[i] & groupbit) && selects(i)) mine = 1;
  int any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) next_reneighbor = step;
  t_zone_ += MPI_Wtime() - t0;
}

void FixMcgZone::pre_exchange()
{
  if (next_reneighbor != update->ntimestep) return;
  next_reneighbor = -1;
  const double t0 = MPI_Wtime();
  LIGGGHTS_MCG::Entities e(lmp, factor_);
  collect_marked();
  const int nops = apply(e);
  marked_.clear();
  e.finish();
  bigint mine = nops, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  ndone_ += all;
  ndone_run_ += all;
  report_operations(all);
  t_zone_ += MPI_Wtime() - t0;
}

void FixMcgZone::report_operations(bigint all) { factor_->count_operations(op(), all); }

void FixMcgZone::collect_marked()
{
  marked_.clear();
  for (FixMassflowMesh *f : factor_->outlets()) {
    for (int tag : LIGGGHTS_MCG::MassflowView::marked(f)) {
      const int i = atom->map(tag);
      if (i < 0 || i >= atom->nlocal) continue;
      if (marked_.empty()) marked_.assign(atom->nlocal, 0);
      marked_[i] = 1;
    }
  }
}

double FixMcgZone::compute_scalar() { return (double)ndone_; }

void FixMcgZone::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double buf[3] = {2.0, (double)ndone_, (double)nleft_};
  int n = 3 * sizeof(double);
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(buf, sizeof(double), 3, fp);
}

void FixMcgZone::restart(char *buf)
{
  const double *d = (const double *)buf;
  if ((int)d[0] >= 1) ndone_ = (bigint)d[1];
  if ((int)d[0] >= 2) nleft_ = (bigint)d[2];
}

double FixMcgZone::max_rad(int type)
{
  // a coarsening zone can make grains up to the target factor
  if (!factor_) factor_ = static_cast<FixMcgFactor *>(modify->find_fix_style("mcg/factor", 0));
  if (!factor_ || type < 1 || type > atom->ntypes) return 0.0;
  return 0.5 * target_ * factor_->primary_diameter(type);
}
