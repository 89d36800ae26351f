/* liggghts-mcg: coarsening zone.  GPL-2.0-or-later, as LIGGGHTS. */

#include "fix_mcg_coarsen.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "fix_mcg_refine.h"
#include "force.h"
#include "mcg_entities.h"
#include "modify.h"
#include "region.h"

#include "pairing.h"
#include "refine_pattern.h"

using namespace LAMMPS_NS;

FixMcgCoarsen::FixMcgCoarsen(LAMMPS *lmp, int narg, char **arg) : FixMcgZone(lmp, narg, arg), search_(2.0)
{
  char msg[200];
  int iarg = iarg_;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "search") == 0) {
      if (iarg + 1 >= narg) error->fix_error(FLERR, this, "keyword 'search' needs a value");
      search_ = force->numeric(FLERR, arg[iarg + 1]);
      if (!(search_ > 0.0)) {
        snprintf(msg, sizeof msg, "'search' must be > 0 (in regular diameters), got '%s'", arg[iarg + 1]);
        error->fix_error(FLERR, this, msg);
      }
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
    if (strcmp(modify->fix[k]->style, "mcg/refine") == 0)
      refiners_.push_back(static_cast<FixMcgRefine *>(modify->fix[k]));
}

bool FixMcgCoarsen::wants(int i) const
{
  return mcg::bundled_factor(factor_->factor()[i]) <= target_ * (1.0 + 1e-9);
}

/* refinement has priority where zones overlap: leave i alone if a refinement zone would
   refine the grain this merge makes */
bool FixMcgCoarsen::refined_here(int i)
{
  const double lb = mcg::bundled_factor(factor_->factor()[i]);
  for (FixMcgRefine *r : refiners_)
    if ((atom->mask[i] & r->groupbit) && lb > r->target() * (1.0 + 1e-9) && r->inside(atom->x[i])) return true;
  return false;
}

int FixMcgCoarsen::apply(LIGGGHTS_MCG::Entities &e)
{
  const int nlocal = atom->nlocal;
  const int ntypes = atom->ntypes;
  std::vector<mcg::Candidate> cand;
  std::vector<int> index;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || !wants(i) || marked(i) || !inside(atom->x[i]) || refined_here(i)) continue;
    mcg::Candidate c;
    for (int d = 0; d < 3; ++d) c.x[d] = atom->x[i][d];
    const double l = factor_->factor()[i];
    c.key = factor_->levels().find(l) * (ntypes + 1) + atom->type[i];
    c.search = search_ * l * factor_->primary_diameter(atom->type[i]);
    c.id = atom->tag[i];
    cand.push_back(c);
    index.push_back(i);
  }
  const std::vector<std::pair<int, int>> pairs = mcg::pair_nearest(cand);

  for (const std::pair<int, int> &pr : pairs) {
    const int a = index[pr.first], b = index[pr.second];  // a: the lower tag, processed first
    const double ma = atom->rmass[a], mb = atom->rmass[b], m = ma + mb;
    const double xa[3] = {atom->x[a][0], atom->x[a][1], atom->x[a][2]};
    const double l = mcg::bundled_factor(factor_->factor()[a]);
    // the paper's rule w = (w1 + w2) / (2 cbrt 2) holds at the regular size; growth from a's
    // radius keeps I omega, so the grain is born (r_reg / r_a)^2 faster
    const double r_reg = 0.5 * l * factor_->primary_diameter(atom->type[a]);
    const double ra = atom->radius[a];
    const double w_scale = 1.0 / (2.0 * std::cbrt(2.0)) * (factor_->keeps_spin() ? (r_reg / ra) * (r_reg / ra) : 1.0);
    double v[3], w[3];
    for (int d = 0; d < 3; ++d) {
      v[d] = (ma * atom->v[a][d] + mb * atom->v[b][d]) / m;
      w[d] = (atom->omega[a][d] + atom->omega[b][d]) * w_scale;
    }
    e.create_merged(a, b, xa, atom->radius[a], l, v, w);
    e.remove(a);
    e.remove(b);
  }
  return (int)pairs.size();
}
