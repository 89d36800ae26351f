/* liggghts-mcg: coarsening zone.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_coarsen.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "fix_mcg_refine.h"
#include "force.h"
#include "mcg_entities.h"
#include "mcg_operations.h"
#include "modify.h"
#include "region.h"

#include "mcg_args.h"
#include "pairing.h"
#include "refine_pattern.h"

using namespace LAMMPS_NS;

FixMcgCoarsen::FixMcgCoarsen(LAMMPS *lmp, int narg, char **arg) : FixMcgZone(lmp, narg, arg), search_(2.0), place_(mcg::Placement::Random)
{
  char msg[200];
  const LIGGGHTS_MCG::FixArgs a(error, this, narg, arg);
  int iarg = iarg_;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "search") == 0) {
      search_ = a.positive(iarg, "a distance in regular diameters");
      iarg += 2;
    } else if (strcmp(arg[iarg], "place") == 0) {
      // random (default): the grain at either partner's place, drawn per pair; lower_tag:
      // always at the lower-tag partner's (the earlier code's rule, for comparison runs)
      place_ = a.second_of(iarg, "random", "lower_tag") ? mcg::Placement::LowerTag : mcg::Placement::Random;
      iarg += 2;
    } else {
      snprintf(msg, sizeof msg, "unknown keyword '%s' (known: region, target, every, search, place)", arg[iarg]);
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

bool FixMcgCoarsen::acts_on_factor(double l) const { return mcg::bundled_factor(l) <= target_ * (1.0 + mcg::TARGET_TOL); }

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

/* the candidates of this rank; the pairing and the merges are mcg_operations' (the same
   pairs on any number of ranks) */
int FixMcgCoarsen::apply(LIGGGHTS_MCG::Entities &e)
{
  std::vector<int> cand;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i)
    if ((atom->mask[i] & groupbit) && wants(i) && !marked(i) && inside(atom->x[i]) && !refined_here(i)) cand.push_back(i);
  return LIGGGHTS_MCG::coarsen_candidates(lmp, factor_, e, cand, search_, place_);
}
