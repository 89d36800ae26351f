/* liggghts-mcg: the count of entities that must be there, and the outlets' deletions.
   GPL-2.0-or-later, as LIGGGHTS. */
#include "mcg_ledger.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace LIGGGHTS_MCG {

void EntityLedger::find_outlets(const Fix *factor_fix)
{
  outlets_.clear();
  for (FixMassflowMesh *f : MassflowView::all(modify))
    if (MassflowView::deletes(f)) outlets_.push_back(f);
  // fixes run their pre_exchange in the order they were defined: an outlet defined before
  // fix mcg/factor deletes its atoms before they can be looked at
  int self = -1;
  for (int k = 0; k < modify->nfix; ++k)
    if (modify->fix[k] == factor_fix) self = k;
  counts_exits_ = true;
  for (int k = 0; k < self; ++k)
    for (FixMassflowMesh *f : outlets_)
      if (modify->fix[k] == f) counts_exits_ = false;
}

void EntityLedger::exits(double out[3]) const
{
  // no deleting outlet (the same on every rank): nothing to sum, and no reduction to pay
  if (outlets_.empty()) {
    out[0] = out[1] = out[2] = 0.0;
    return;
  }
  MPI_Allreduce(exits_, out, 3, MPI_DOUBLE, MPI_SUM, world);
}

void EntityLedger::set_exits(const double in[3])
{
  for (int k = 0; k < 3; ++k) exits_[k] = comm->me == 0 ? in[k] : 0.0;
}

void EntityLedger::note_leaving(const double *l)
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
  double **const x = atom->x;
  for (int i = 0; i < atom->nlocal && leaving_.size() < 5 * MAX_NAMED; ++i)
    if (x[i][0] < lo[0] || x[i][0] >= hi[0] || x[i][1] < lo[1] || x[i][1] >= hi[1] || x[i][2] < lo[2] ||
        x[i][2] >= hi[2]) {
      const double rec[5] = {(double)atom->tag[i], x[i][0], x[i][1], x[i][2], l[i]};
      leaving_.insert(leaving_.end(), rec, rec + 5);
    }
}

/* atoms deleted by outlets so far (read without compute_vector(), which would restart the
   outlet's rate window) */
double EntityLedger::outlet_deletions() const
{
  double deleted = 0.0;
  for (FixMassflowMesh *f : outlets_) deleted += MassflowView::deleted(f);
  return deleted;
}

void EntityLedger::check(bool setup, bigint inserted, bigint present)
{
  const double deleted = outlet_deletions();
  if (setup || expected_ < 0) {
    expected_ = present;
    deleted_by_outlets_ = deleted;
    created_ = 0;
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

/* per outlet: the length of its ID, the ID's characters, the number of marks, the marks'
   tags (rank 0's buffer holds them all) */
void EntityLedger::pack_marks(std::vector<double> &buf) const
{
  buf.push_back((double)outlets_.size());
  for (FixMassflowMesh *f : outlets_) {
    const std::vector<int> &mine = MassflowView::marked(f);
    int n = (int)mine.size();
    std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    int total = 0;
    for (int p = 0; p < comm->nprocs; ++p) {
      displs[p] = total;
      total += counts[p];
    }
    std::vector<int> all(comm->me == 0 ? std::max(total, 1) : 1);
    MPI_Gatherv(const_cast<int *>(mine.data()), n, MPI_INT, all.data(), counts.data(), displs.data(), MPI_INT, 0,
                world);
    const size_t len = strlen(f->id);
    buf.push_back((double)len);
    for (size_t c = 0; c < len; ++c) buf.push_back((double)(unsigned char)f->id[c]);
    buf.push_back((double)total);
    for (int k = 0; k < total && comm->me == 0; ++k) buf.push_back((double)all[k]);
  }
}

std::size_t EntityLedger::unpack_marks(const double *d, std::size_t k)
{
  restart_marks_.clear();
  const int nout = (int)d[k++];
  for (int o = 0; o < nout; ++o) {
    std::string id;
    const int len = (int)d[k++];
    for (int c = 0; c < len; ++c) id += (char)(int)d[k++];
    const int ntags = (int)d[k++];
    std::vector<int> tags(ntags);
    for (int t = 0; t < ntags; ++t) tags[t] = (int)d[k++];
    restart_marks_.push_back(std::make_pair(id, tags));
  }
  return k;
}

/* the atoms each deleting outlet had counted but not deleted when the restart file was
   written: handed back to it (those on this rank), so that it deletes them at its next
   exchange. Once, in the first run after read_restart. */
void EntityLedger::restore_marks()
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
    std::vector<int> &list = MassflowView::marked_list(f);
    for (int tag : m.second) {
      const int i = atom->map(tag);
      if (i >= 0 && i < atom->nlocal && std::find(list.begin(), list.end(), tag) == list.end()) list.push_back(tag);
    }
  }
  restart_marks_.clear();
}

}  // namespace LIGGGHTS_MCG
