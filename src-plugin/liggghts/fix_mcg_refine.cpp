/* liggghts-mcg: refinement zone.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_refine.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "atom.h"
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
