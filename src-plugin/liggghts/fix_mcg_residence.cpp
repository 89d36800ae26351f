/* liggghts-mcg: residence time in a zone per represented primary.  GPL-2.0-or-later. */
#include "fix_mcg_residence.h"

#include <cstdio>
#include <cstring>
#include <mpi.h>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "fix_property_atom.h"
#include "force.h"
#include "modify.h"
#include "region.h"
#include "residence.h"
#include "update.h"

#include "mcg_args.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixMcgResidence::FixMcgResidence(LAMMPS *lmp, int narg, char **arg)
  : Fix(lmp, narg, arg), region_id_(NULL), prop_id_(NULL), region_(NULL), bbox_(false), t0_(0.0), t1_(-1.0),
    fix_rec_(NULL), factor_(NULL), sums_step_(-1)
{
  bool have_start = false, have_end = false;
  char msg[256];
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) {
      snprintf(msg, sizeof msg, "keyword '%s' needs a value", arg[iarg]);
      error->fix_error(FLERR, this, msg);
    }
    if (strcmp(arg[iarg], "region") == 0) {
      const int ir = domain->find_region(arg[iarg + 1]);
      if (ir < 0) {
        snprintf(msg, sizeof msg, "unknown region '%s'", arg[iarg + 1]);
        error->fix_error(FLERR, this, msg);
      }
      region_id_ = new char[strlen(arg[iarg + 1]) + 1];
      strcpy(region_id_, arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "start") == 0) {
      t0_ = a.at_least(iarg, 0.0, "a simulation time");
      have_start = true;
    } else if (strcmp(arg[iarg], "end") == 0) {
      t1_ = a.positive(iarg, "a simulation time");
      have_end = true;
    } else {
      snprintf(msg, sizeof msg, "unknown keyword '%s' (known: region start end)", arg[iarg]);
      error->fix_error(FLERR, this, msg);
    }
  }
  if (!region_id_) error->fix_error(FLERR, this, "keyword 'region' is required");
  if (!have_start || !have_end) error->fix_error(FLERR, this, "keywords 'start' and 'end' (simulation times of the window) are required");
  if (t0_ < 0.0 || t1_ <= t0_) {
    snprintf(msg, sizeof msg, "the window needs 0 <= start < end, got start %g end %g", t0_, t1_);
    error->fix_error(FLERR, this, msg);
  }
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
  nevery = 1;
  prop_id_ = new char[strlen(id) + 8];
  sprintf(prop_id_, "mcgRes_%s", id);
  for (double &s : sums_) s = 0.0;
}

FixMcgResidence::~FixMcgResidence()
{
  delete[] region_id_;
  delete[] prop_id_;
}

void FixMcgResidence::post_create()
{
  fix_rec_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property(prop_id_, "property/atom", "vector", 2, 0, style, false));
  if (!fix_rec_) {
    const char *fixarg[10] = {prop_id_, "all", "property/atom", prop_id_, "vector",
                              "yes" /*restart*/, "no" /*ghost*/, "no" /*reverse*/, "0.", "0."};
    fix_rec_ = modify->add_fix_property_atom(10, const_cast<char **>(fixarg), style);
  }
}

int FixMcgResidence::setmask() { return END_OF_STEP; }

void FixMcgResidence::init()
{
  const int ir = domain->find_region(region_id_);
  if (ir < 0) {
    char msg[256];
    snprintf(msg, sizeof msg, "region '%s' no longer exists", region_id_);
    error->fix_error(FLERR, this, msg);
  }
  region_ = domain->regions[ir];
  bbox_ = region_->bboxflag && !region_->dynamic_check();
  if (bbox_) {
    lo_[0] = region_->extent_xlo; lo_[1] = region_->extent_ylo; lo_[2] = region_->extent_zlo;
    hi_[0] = region_->extent_xhi; hi_[1] = region_->extent_yhi; hi_[2] = region_->extent_zhi;
  }
  fix_rec_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property(prop_id_, "property/atom", "vector", 2, 0, style));
  factor_ = static_cast<FixMcgFactor *>(modify->find_fix_style("mcg/factor", 0));
}

/* the region's own test, after the bounding box (strict: a point on the box goes to the test) */
bool FixMcgResidence::in_region(const double *x) const
{
  if (bbox_)
    for (int d = 0; d < 3; ++d)
      if (x[d] < lo_[d] || x[d] > hi_[d]) return false;
  return region_->match(x[0], x[1], x[2]);
}

void FixMcgResidence::end_of_step()
{
  sums_step_ = -1;
  const double dt = update->dt;
  // the step that just ended covered [t - dt, t); simulation time as step x timestep, which
  // a restart restores (LIGGGHTS' accumulated time is not in its restart files)
  const double t = (update->ntimestep - 1) * dt;
  if (t < t0_ - 0.5 * dt || t >= t1_ - 0.5 * dt) return;
  double **rec = fix_rec_->array_atom;
  double **x = atom->x;
  const int *mask = atom->mask;
  region_->prematch();
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit) || !in_region(x[i])) continue;
    mcg::residence::Record r{rec[i][0], rec[i][1]};
    mcg::residence::add(r, dt);
    rec[i][0] = r.mean;
    rec[i][1] = r.m2;
  }
}

/* sums over the group, each entity weighted by the primaries it stands for (l^3) */
double FixMcgResidence::compute_vector(int n)
{
  if (sums_step_ != update->ntimestep) {
    sums_step_ = update->ntimestep;
    double loc[4] = {0.0, 0.0, 0.0, 0.0};
    double **rec = fix_rec_->array_atom;
    double **x = atom->x;
    const int *mask = atom->mask;
    const double *l = factor_ ? factor_->factor() : NULL;
    if (region_) region_->prematch();
    for (int i = 0; i < atom->nlocal; ++i) {
      if (!(mask[i] & groupbit)) continue;
      const double w = l ? l[i] * l[i] * l[i] : 1.0;
      loc[0] += w * rec[i][0];
      if (region_ && in_region(x[i])) loc[1] += w;
      loc[2] += w;
      if (rec[i][0] > 0.0) loc[3] += w;
    }
    MPI_Allreduce(loc, sums_, 4, MPI_DOUBLE, MPI_SUM, world);
  }
  switch (n) {
    case 0: return sums_[2] > 0 ? sums_[0] / sums_[2] : 0.0;
    case 1: return sums_[1];
    case 2: return sums_[2];
    default: return sums_[2] > 0 ? sums_[3] / sums_[2] : 0.0;
  }
}
