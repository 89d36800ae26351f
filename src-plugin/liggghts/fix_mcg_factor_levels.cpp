/* liggghts-mcg: fix mcg/factor's factor levels: each new atom's factor, the levels known to
   all ranks, each local and ghost atom's level index, the lightest entity per type and level,
   and the contact-model check whenever a level appears.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_factor.h"
#include "mcg_log.h"

#include <cmath>
#include <cstring>
#include <algorithm>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_property_atom.h"
#include "memory.h"

using namespace LAMMPS_NS;

static const double FACTOR_TOL = mcg::FACTOR_TOL;  // relative: D/d_p within this of 1 counts as 1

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
  // the box's widest side: a grain may be squeezed into a narrower gap, none is wider than all
  const double box_extent =
      std::max(domain->xprd, std::max(domain->yprd, domain->dimension == 3 ? domain->zprd : domain->yprd));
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
      if (2.0 * radius[i] > box_extent) {
        // no grain is wider than the box: a diameter never set (create_atoms makes grains of 1 m) would
        // otherwise become a huge factor level and overflow the neighbour lists
        if (!bad)
          snprintf(msg, sizeof msg,
                   "Fix mcg/factor: atom %d of type %d has diameter %g m (factor %g), larger than the box "
                   "(%g m across its widest side). Was its diameter set? create_atoms makes grains of 1 m: "
                   "follow it with 'set ... diameter'.", (int)atom->tag[i], type[i], 2.0 * radius[i], f,
                   box_extent);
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
  ledger_.check(setup, all[0], all[2]);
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
