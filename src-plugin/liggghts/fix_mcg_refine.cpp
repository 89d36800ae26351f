/* liggghts-mcg: refinement zone.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_refine.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "mcg_log.h"
#include "update.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "mcg_entities.h"
#include "mcg_operations.h"
#include "region.h"

#include "refine_pattern.h"

#include "mcg_args.h"

using namespace LAMMPS_NS;

FixMcgRefine::FixMcgRefine(LAMMPS *lmp, int narg, char **arg) : FixMcgZone(lmp, narg, arg), touching_(false), random_(false), rigid_(false), seed_(0)
{
  char msg[200];
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  int iarg = iarg_;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "pattern") == 0) {
      touching_ = a.second_of(iarg, "paper", "touching");
      iarg += 2;
    } else if (strcmp(arg[iarg], "orient") == 0) {
      random_ = a.second_of(iarg, "axes", "random");
      iarg += 2;
    } else if (strcmp(arg[iarg], "spin") == 0) {
      rigid_ = a.second_of(iarg, "paper", "rigid");
      iarg += 2;
    } else if (strcmp(arg[iarg], "seed") == 0) {
      seed_ = (unsigned long long)a.integer(iarg, 1, "a positive integer");
      iarg += 2;
    } else {
      snprintf(msg, sizeof msg, "unknown keyword '%s' (known: region, target, every, pattern, orient, spin, seed)", arg[iarg]);
      error->fix_error(FLERR, this, msg);
    }
  }
  if (seed_ && !random_) error->fix_error(FLERR, this, "keyword 'seed' is only used with 'orient random'");
  if (random_ && !seed_) seed_ = 5489;  // a fixed default: runs are reproducible
  vector_flag = 1;
  size_vector = 2;
  extvector = 1;
}

int FixMcgRefine::setmask() { return FixMcgZone::setmask() | FixConst::PRE_NEIGHBOR; }

/* After every exchange (a re-neighbouring): the entities of the last look that are now out
   of the zone and still above its target left it unrefined; then the new look. Between two
   re-neighbourings an entity moves less than half the skin, so one that crosses the zone
   between two passes is inside at some look unless the zone is thinner than that. */
void FixMcgRefine::pre_neighbor()
{
  if (!factor_) return;
  const double t0 = MPI_Wtime();
  if (region_) region_->prematch();
  const int nlocal = atom->nlocal;
  int left = 0;
  for (int t : inside_above_) {
    const int i = atom->map(t);
    if (i >= 0 && i < nlocal && wants(i) && !inside(atom->x[i])) ++left;
  }
  std::vector<int> mine;
  for (int i = 0; i < nlocal; ++i)
    if ((atom->mask[i] & groupbit) && wants(i) && inside(atom->x[i])) mine.push_back((int)atom->tag[i]);
  int n = (int)mine.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  inside_above_.resize(displs[comm->nprocs - 1] + counts[comm->nprocs - 1]);
  MPI_Allgatherv(mine.data(), n, MPI_INT, inside_above_.data(), counts.data(), displs.data(), MPI_INT, world);
  int all = 0;
  MPI_Allreduce(&left, &all, 1, MPI_INT, MPI_SUM, world);
  nleft_ += all;
  t_zone_ += MPI_Wtime() - t0;
}

double FixMcgRefine::compute_vector(int n) { return n == 0 ? (double)ndone_ : (double)nleft_; }

void FixMcgRefine::post_run()
{
  FixMcgZone::post_run();
  if (comm->me == 0) {
    char line[300];
    snprintf(line, sizeof line, "%s %s: %ld entities left the zone above its target so far (entered after a pass, "
             "out before the next)", style, id, (long)nleft_);
    mcg_log_line(screen, logfile, line);
  }
}

bool FixMcgRefine::acts_on_factor(double l) const { return l > target_ * (1.0 + mcg::TARGET_TOL); }

bool FixMcgRefine::wants(int i) const
{
  // a grain still growing is refined too, its pattern laid out on its current radius (the
  // children start inside its current sphere: no overlap it did not have), so that no coarse
  // grain passes a zone unrefined while it grows
  return factor_->factor()[i] > target_ * (1.0 + mcg::TARGET_TOL);
}

int FixMcgRefine::apply(LIGGGHTS_MCG::Entities &e)
{
  // the parents are decided before any atom is created (creation appends at nlocal)
  std::vector<int> parents;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i)
    if ((atom->mask[i] & groupbit) && wants(i) && !marked(i) && inside(atom->x[i])) parents.push_back(i);
  LIGGGHTS_MCG::RefineOptions opt;
  opt.touching = touching_;
  opt.random = random_;
  opt.seed = seed_;
  opt.rigid = rigid_;
  for (int p : parents) LIGGGHTS_MCG::refine_entity(lmp, factor_, e, p, target_, opt);
  return (int)parents.size();
}
