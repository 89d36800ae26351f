/* liggghts-mcg: dynamic load balance by shifting the processor cut planes.
   GPL-2.0-or-later, as LIGGGHTS. See fix_mcg_balance.h. */

#include "fix_mcg_balance.h"
#include "mcg_log.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "irregular.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include "balance.h"
#include "mcg_args.h"
#include "tolerances.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixMcgBalance::FixMcgBalance(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), every_(1000), thresh_(1.1), recount_(0.05), weight_(ENTITIES), bins_(200),
  next_check_(0), natoms_last_(0), pending_(false), imb_last_(1.0), imb_before_(1.0), imb_after_(1.0),
  nbalance_(0)
{
  char msg[300];
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  dims_[0] = dims_[1] = dims_[2] = 1;
  int iarg = 3;
  while (iarg < narg) {
    const char *key = arg[iarg];
    const char *val = a.value(iarg, "a value");
    if (strcmp(key, "every") == 0) {
      every_ = a.steps(iarg);
    } else if (strcmp(key, "thresh") == 0) {
      thresh_ = a.at_least(iarg, 1.0, "a max / mean ratio");
    } else if (strcmp(key, "recount") == 0) {
      recount_ = a.at_least(iarg, 0.0, "a fraction (0: off)");
    } else if (strcmp(key, "bins") == 0) {
      bins_ = a.integer(iarg, 10, "a number of bins per rank along an axis");
    } else if (strcmp(key, "dims") == 0) {
      dims_[0] = dims_[1] = dims_[2] = 0;
      const size_t n = strlen(val);
      for (size_t k = 0; k < n; ++k) {
        const char c = val[k];
        if (c < 'x' || c > 'z' || n > 3) {
          snprintf(msg, sizeof msg, "'dims' takes the axes as letters x, y, z (e.g. 'xz'), got '%s'", val);
          error->fix_error(FLERR, this, msg);
        }
        dims_[c - 'x'] = 1;
      }
    } else if (strcmp(key, "weight") == 0) {
      if (strcmp(val, "entities") == 0) weight_ = ENTITIES;
      else if (strcmp(val, "neighbors") == 0) weight_ = NEIGHBORS;
      else {
        snprintf(msg, sizeof msg, "'weight' must be 'entities' or 'neighbors', got '%s'", val);
        error->fix_error(FLERR, this, msg);
      }
    } else {
      snprintf(msg, sizeof msg, "unknown keyword '%s' (known: every, thresh, dims, weight, recount, bins)", key);
      error->fix_error(FLERR, this, msg);
    }
    iarg += 2;
  }
  if (domain->triclinic) error->fix_error(FLERR, this, "needs an orthogonal box");

  box_change_domain = 1;  // LIGGGHTS then re-sets comm, bins and meshes at each re-neighbouring
  force_reneighbor = 1;
  next_reneighbor = -1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
}

int FixMcgBalance::setmask() { return POST_INTEGRATE | PRE_EXCHANGE; }

void FixMcgBalance::init()
{
  // it moves atoms between ranks: every fix that creates, deletes or looks up atoms in
  // pre_exchange (insertion, outlets, MCG zones) must have run before it
  const int me = modify->find_fix(id);
  for (int j = me + 1; j < modify->nfix; ++j) {
    if (!(modify->fmask[j] & PRE_EXCHANGE)) continue;
    const char *s = modify->fix[j]->style;
    if (strncmp(s, "contacthistory", 14) == 0 || strcmp(s, "contactproperty/atom") == 0 ||
        strcmp(s, "property/atom") == 0 || strncmp(s, "mesh/surface", 12) == 0)
      continue;  // run first anyway, or do nothing with atoms there
    char msg[400];
    snprintf(msg, sizeof msg,
             "must be defined after fix %s (style %s): it moves atoms between ranks at re-neighbouring and "
             "must act after every fix that creates or deletes atoms then", modify->fix[j]->id, s);
    error->fix_error(FLERR, this, msg);
  }
  pending_ = false;
}

void FixMcgBalance::local_weights(std::vector<double> &w, bool neighbors_valid)
{
  const int nlocal = atom->nlocal;
  w.assign(nlocal, 1.0);
  if (weight_ != NEIGHBORS || !neighbors_valid) return;
  NeighList *list = force->pair ? force->pair->list : NULL;
  if (!list || list->inum != nlocal) return;  // no list yet, or atoms changed since: count entities
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    if (i >= 0 && i < nlocal) w[i] = 1.0 + list->numneigh[i];
  }
}

double FixMcgBalance::measure(const std::vector<double> &w)
{
  double loc = 0.0;
  for (double x : w) loc += x;
  double mx = 0.0, sum = 0.0;
  MPI_Allreduce(&loc, &mx, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&loc, &sum, 1, MPI_DOUBLE, MPI_SUM, world);
  return sum > 0.0 ? mx * comm->nprocs / sum : 1.0;
}

void FixMcgBalance::plan(const std::vector<double> &w)
{
  double *split[3] = {comm->xsplit, comm->ysplit, comm->zsplit};
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  pending_ = false;
  for (int d = 0; d < 3; ++d) {
    const int P = comm->procgrid[d];
    if (!dims_[d] || P < 2) continue;
    const int nb = bins_ * P;
    std::vector<double> loc(nb, 0.0), hist(nb, 0.0);
    const double lo = domain->boxlo[d], prd = domain->prd[d];
    for (int i = 0; i < nlocal; ++i) {
      int b = int((x[i][d] - lo) / prd * nb);
      b = b < 0 ? 0 : (b >= nb ? nb - 1 : b);
      loc[b] += w[i];
    }
    MPI_Allreduce(loc.data(), hist.data(), nb, MPI_DOUBLE, MPI_SUM, world);
    const std::vector<double> old(split[d], split[d] + P + 1);
    cuts_[d] = mcg::shift_cuts(hist, old, neighbor->cutneighmax / prd);
    for (int i = 1; i < P; ++i)
      if (std::fabs(cuts_[d][i] - old[i]) > mcg::CUT_MOVE_TOL) pending_ = true;
  }
}

void FixMcgBalance::apply()
{
  double *split[3] = {comm->xsplit, comm->ysplit, comm->zsplit};
  domain->pbc();  // every atom inside the box, as the irregular migration needs
  domain->reset_box();
  std::string cuts;
  for (int d = 0; d < 3; ++d) {
    const int P = comm->procgrid[d];
    if (!dims_[d] || P < 2 || (int)cuts_[d].size() != P + 1) continue;
    char buf[40];
    snprintf(buf, sizeof buf, " %c", 'x' + d);
    cuts += buf;
    for (int i = 0; i <= P; ++i) {
      split[d][i] = cuts_[d][i];
      snprintf(buf, sizeof buf, " %.4g", cuts_[d][i]);
      cuts += buf;
    }
  }
  comm->uniform = 0;
  domain->set_local_box();
  Irregular *irregular = new Irregular(lmp);
  irregular->migrate_atoms();
  delete irregular;
  pending_ = false;
  ++nbalance_;

  // the imbalance after: measured by entities; with neighbour weights, the entity count
  // stands in until the next neighbour list
  std::vector<double> w(atom->nlocal, 1.0);
  imb_after_ = measure(w);
  if (comm->me == 0) {
    char line[600];
    snprintf(line, sizeof line, "fix mcg/balance %s: step " BIGINT_FORMAT ": imbalance %.3f -> %.3f (%s), cuts%s",
             id, update->ntimestep, imb_before_, imb_after_, weight_ == ENTITIES ? "entities" : "neighbors, after: entities",
             cuts.c_str());
    mcg_log_line(screen, logfile, line);
  }
}

void FixMcgBalance::check(bool neighbors_valid)
{
  next_check_ = update->ntimestep + every_;
  natoms_last_ = atom->natoms;
  if (comm->nprocs == 1) return;
  std::vector<double> w;
  local_weights(w, neighbors_valid);
  imb_last_ = measure(w);
  if (imb_last_ <= thresh_) return;
  imb_before_ = imb_last_;
  plan(w);
}

void FixMcgBalance::setup_pre_exchange()
{
  if (comm->nprocs == 1) return;
  for (int d = 0; d < 3; ++d) {
    const int P = comm->procgrid[d];
    if (dims_[d] && P > 1 && P * neighbor->cutneighmax > domain->prd[d]) {
      char msg[300];
      snprintf(msg, sizeof msg, "%d ranks along %c need slabs of at least the ghost cut-off %g, but the box is %g long",
               P, 'x' + d, neighbor->cutneighmax, domain->prd[d]);
      error->fix_error(FLERR, this, msg);
    }
  }
  check(false);
  if (pending_) apply();
}

void FixMcgBalance::post_integrate()
{
  if (comm->nprocs == 1) return;
  bool due = update->ntimestep >= next_check_;
  if (!due && recount_ > 0.0 && natoms_last_ > 0)
    due = std::fabs(double(atom->natoms - natoms_last_)) > recount_ * double(natoms_last_);
  if (!due) return;
  check(true);
  if (pending_) next_reneighbor = update->ntimestep;
}

void FixMcgBalance::pre_exchange()
{
  if (!pending_ || next_reneighbor != update->ntimestep) return;
  next_reneighbor = -1;
  apply();
}

/* 1: imbalance at the last check, 2: before the last rebalance, 3: after it, 4: rebalances */
double FixMcgBalance::compute_vector(int n)
{
  switch (n) {
    case 0: return imb_last_;
    case 1: return imb_before_;
    case 2: return imb_after_;
    case 3: return nbalance_;
  }
  return 0.0;
}
