/* liggghts-mcg: coarsening zone.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_coarsen.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "fix_mcg_refine.h"
#include "force.h"
#include "mcg_entities.h"
#include "modify.h"
#include "region.h"

#include "mcg_args.h"
#include "pairing.h"
#include "refine_pattern.h"

using namespace LAMMPS_NS;

FixMcgCoarsen::FixMcgCoarsen(LAMMPS *lmp, int narg, char **arg) : FixMcgZone(lmp, narg, arg), search_(2.0)
{
  char msg[200];
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  int iarg = iarg_;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "search") == 0) {
      search_ = a.positive(iarg, "a distance in regular diameters");
      iarg += 2;
    } else {
      snprintf(msg, sizeof msg, "unknown keyword '%s' (known: region, target, every, search)", arg[iarg]);
      error->fix_error(FLERR, this, msg);
    }
  }
}

void FixMcgCoarsen::init()
{
  FixMcgZone::init();
  refiners_.clear();
  for (int k = 0; k < modify->nfix; ++k)
    if (FixMcgRefine *r = dynamic_cast<FixMcgRefine *>(modify->fix[k])) refiners_.push_back(r);
}

bool FixMcgCoarsen::wants(int i) const
{
  return mcg::bundled_factor(factor_->factor()[i]) <= target_ * (1.0 + mcg::TARGET_TOL);
}

/* refinement has priority where zones overlap: leave i alone if a refinement zone would
   refine the grain this merge makes */
bool FixMcgCoarsen::refined_here(int i)
{
  const double lb = mcg::bundled_factor(factor_->factor()[i]);
  for (FixMcgRefine *r : refiners_)
    if ((atom->mask[i] & r->groupbit) && lb > r->target() * (1.0 + mcg::TARGET_TOL) && r->inside(atom->x[i])) return true;
  return false;
}

/* The candidates of every rank are gathered (position, key, search radius, tag: 6 numbers
   each), and every rank pairs the same global set by the same rule (physics/pairing.h, in
   tag order, minimum-image distances along periodic axes): the pairs do not depend on the
   decomposition, and a pair across a rank boundary or a periodic boundary is made like any
   other. The owner of the lower-tag partner a makes the grain; the owner of b sends b's
   record (mass, velocities, groups, properties) to it and deletes b. */
int FixMcgCoarsen::apply(LIGGGHTS_MCG::Entities &e)
{
  const int nlocal = atom->nlocal;
  const int ntypes = atom->ntypes;
  const int NC = 6;
  std::vector<double> mine;
  std::vector<int> local_of;  // candidate -> local index, for this rank's candidates
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || !wants(i) || marked(i) || !inside(atom->x[i]) || refined_here(i)) continue;
    const double l = factor_->factor()[i];
    const double rec[NC] = {atom->x[i][0], atom->x[i][1], atom->x[i][2],
                            (double)mcg::pairing_key(l, atom->type[i], ntypes),
                            search_ * l * factor_->primary_diameter(atom->type[i]), (double)atom->tag[i]};
    mine.insert(mine.end(), rec, rec + NC);
    local_of.push_back(i);
  }
  std::vector<int> from;  // owner rank of every gathered candidate
  const std::vector<double> all = gather(mine, NC, from);
  const int n = (int)from.size();
  if (n < 2) return 0;
  std::vector<mcg::Candidate> cand(n);
  for (int k = 0; k < n; ++k) {
    const double *r = &all[(size_t)NC * k];
    mcg::Candidate &c = cand[k];
    for (int d = 0; d < 3; ++d) c.x[d] = r[d];
    c.key = (long long)r[3];
    c.search = r[4];
    c.id = (long)r[5];
  }
  mcg::PairBox box;
  for (int d = 0; d < 3; ++d) {
    box.periodic[d] = domain->periodicity[d] != 0;
    box.lo[d] = domain->boxlo[d];
    box.len[d] = domain->prd[d];
  }
  const std::vector<std::pair<int, int>> pairs = mcg::pair_nearest(cand, box);

  // this rank's candidates are a contiguous block of the gathered list
  int first = 0;
  while (first < n && from[first] != comm->me) ++first;
  auto local = [&](int k) { return local_of[k - first]; };

  // records of the partners b whose a lives on another rank
  const int NR = e.record_size();
  std::vector<double> out;
  for (const std::pair<int, int> &pr : pairs) {
    if (from[pr.second] != comm->me || from[pr.first] == comm->me) continue;
    const int b = local(pr.second);
    out.push_back((double)atom->tag[b]);
    out.resize(out.size() + NR);
    e.pack_record(b, &out[out.size() - NR]);
  }
  std::vector<int> rfrom;
  const std::vector<double> remote = gather(out, NR + 1, rfrom);
  std::unordered_map<long, const double *> by_tag;
  for (size_t q = 0; q < rfrom.size(); ++q) by_tag[(long)remote[q * (NR + 1)]] = &remote[q * (NR + 1) + 1];
  std::vector<double> brec(NR);
  int made = 0;

  for (const std::pair<int, int> &pr : pairs) {
    if (from[pr.second] == comm->me) e.remove(local(pr.second));
    if (from[pr.first] != comm->me) continue;
    const int a = local(pr.first);  // the lower tag, processed first
    const double *rb = nullptr;
    if (from[pr.second] == comm->me) {
      e.pack_record(local(pr.second), brec.data());
      rb = brec.data();
    } else {
      const auto it = by_tag.find(cand[pr.second].id);
      if (it != by_tag.end()) rb = it->second;
      if (!rb) error->one(FLERR, "fix mcg/coarsen: the record of a partner on another rank did not arrive");
    }
    const LIGGGHTS_MCG::Record B(rb);
    const double ma = atom->rmass[a], mb = B.mass(), m = ma + mb;
    const double xa[3] = {atom->x[a][0], atom->x[a][1], atom->x[a][2]};
    const double l = mcg::bundled_factor(factor_->factor()[a]);
    // the paper's rule w = (w1 + w2) / (2 cbrt 2) holds at the regular size; growth from a's
    // radius keeps I omega, so the grain is born (r_reg / r_a)^2 faster
    const double r_reg = 0.5 * l * factor_->primary_diameter(atom->type[a]);
    const double ra = atom->radius[a];
    const double w_scale = 1.0 / (2.0 * std::cbrt(2.0)) * (factor_->keeps_spin() ? (r_reg / ra) * (r_reg / ra) : 1.0);
    double v[3], w[3];
    for (int d = 0; d < 3; ++d) {
      v[d] = (ma * atom->v[a][d] + mb * B.v()[d]) / m;
      w[d] = (atom->omega[a][d] + B.omega()[d]) * w_scale;
    }
    e.create_merged(a, rb, xa, ra, l, v, w);
    e.remove(a);
    ++made;
  }
  return made;
}

/* every rank's rows of `width` numbers, in rank order, on every rank; from[k]: the rank of row k */
std::vector<double> FixMcgCoarsen::gather(const std::vector<double> &mine, int width, std::vector<int> &from)
{
  const int nprocs = comm->nprocs;
  int count = (int)mine.size();
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  const int total = displs[nprocs - 1] + counts[nprocs - 1];
  std::vector<double> all(total);
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, world);
  from.clear();
  for (int p = 0; p < nprocs; ++p)
    for (int k = 0; k < counts[p] / width; ++k) from.push_back(p);
  return all;
}
