/* liggghts-mcg: create and delete entities in a fix's pre_exchange.  GPL-2.0-or-later. */

#include "mcg_entities.h"

#include <algorithm>
#include <cstring>
#include <functional>

#include "atom.h"
#include "error.h"
#include <cstdio>
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "fix.h"
#include "fix_mcg_factor.h"
#include "fix_property_atom.h"
#include "modify.h"

using namespace LIGGGHTS_MCG;

Entities::Entities(LAMMPS *lmp, FixMcgFactor *factor) : Pointers(lmp), factor_(factor), ncreated_(0)
{
  // every fix property/atom except the factor itself is inherited
  for (int k = 0; k < modify->nfix; ++k) {
    Fix *f = modify->fix[k];
    if (strcmp(f->style, "property/atom") != 0) continue;
    if (f == (Fix *)factor_->property()) continue;
    props_.push_back(static_cast<FixPropertyAtom *>(f));
  }
  // create_attribute fixes get their defaults for new atoms (as fix insert does)
  for (int k = 0; k < modify->nfix; ++k)
    if (modify->fix[k]->create_attribute) modify->fix[k]->pre_set_arrays();
}

/* an atom of p's type at x, with p's image (remapped into the box), mask and density;
   arrays may be reallocated here: no pointer into them is kept across this call */
int Entities::new_atom(int from, const double *xin)
{
  double x[3] = {xin[0], xin[1], xin[2]};
  atom->avec->create_atom(atom->type[from], x);
  const int m = atom->nlocal - 1;
  atom->mask[m] = atom->mask[from];
  atom->image[m] = atom->image[from];
  domain->remap(atom->x[m], atom->image[m]);
  if (atom->density_flag) atom->density[m] = atom->density[from];
  for (int k = 0; k < modify->nfix; ++k)
    if (modify->fix[k]->create_attribute) modify->fix[k]->set_arrays(m);
  ++ncreated_;
  return m;
}

/* per-atom properties of m: wa * (those of a) + (1 - wa) * (those of b) */
void Entities::inherit(int m, int a, int b, double wa)
{
  const double wb = 1.0 - wa;
  for (FixPropertyAtom *p : props_) {
    if (p->size_peratom_cols == 0) {
      double *v = p->vector_atom;
      v[m] = wa * v[a] + wb * v[b];
    } else {
      double **v = p->array_atom;
      for (int c = 0; c < p->size_peratom_cols; ++c) v[m][c] = wa * v[a][c] + wb * v[b][c];
    }
  }
}

int Entities::create_from(int p, const double *x, double r, double l, double mass, const double *v,
                          const double *w)
{
  const int m = new_atom(p, x);
  atom->radius[m] = r;
  atom->rmass[m] = mass;
  for (int d = 0; d < 3; ++d) {
    atom->v[m][d] = v[d];
    atom->omega[m][d] = w[d];
  }
  factor_->factor()[m] = factor_->snap(l);
  inherit(m, p, p, 1.0);
  return m;
}

int Entities::create_merged(int a, int b, const double *x, double r, double l, const double *v, const double *w)
{
  const double ma = atom->rmass[a], mb = atom->rmass[b];
  const int m = new_atom(a, x);
  atom->mask[m] = atom->mask[a] | atom->mask[b];
  if (atom->density_flag) atom->density[m] = (ma * atom->density[a] + mb * atom->density[b]) / (ma + mb);
  atom->radius[m] = r;
  atom->rmass[m] = ma + mb;
  for (int d = 0; d < 3; ++d) {
    atom->v[m][d] = v[d];
    atom->omega[m][d] = w[d];
  }
  factor_->factor()[m] = factor_->snap(l);
  inherit(m, a, b, ma / (ma + mb));
  return m;
}

void Entities::assign_tags()
{
  int *const tag = atom->tag;
  const int nlocal = atom->nlocal;
  int maxtag = 0, nnew = 0;
  for (int i = 0; i < nlocal; ++i) {
    maxtag = std::max(maxtag, tag[i]);
    if (tag[i] == 0) ++nnew;
  }
  int maxall = 0, before = 0;
  MPI_Allreduce(&maxtag, &maxall, 1, MPI_INT, MPI_MAX, world);
  MPI_Scan(&nnew, &before, 1, MPI_INT, MPI_SUM, world);
  int total = 0;
  MPI_Allreduce(&nnew, &total, 1, MPI_INT, MPI_SUM, world);
  const int base = std::max(maxall, factor_->tag_floor());
  // tags only grow (a removed entity's tag is not given again): they are int
  if ((bigint)base + total > (bigint)MAXTAGINT) {
    char msg[300];
    snprintf(msg, sizeof msg, "MCG: atom IDs would exceed the largest ID %d (highest so far %d, %d new): the run "
             "created and removed too many entities for the 32-bit atom IDs of LIGGGHTS 3.8", (int)MAXTAGINT, base, total);
    error->all(FLERR, msg);
  }
  int next = base + before - nnew + 1;
  for (int i = 0; i < nlocal; ++i)
    if (tag[i] == 0) tag[i] = next++;
  factor_->set_tag_floor(base + total);
}

bigint Entities::finish()
{
  bigint mine[2] = {(bigint)ncreated_, (bigint)doomed_.size()}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] == 0 && all[1] == 0) return 0;
  // tags first, above every tag that existed this step (also those removed by another zone
  // before): a new entity never takes the tag of one removed in the same step, to which a
  // neighbour's contact history may still point
  if (all[0] > 0) assign_tags();
  // delete from the highest index down: the last atom moves into each hole
  std::sort(doomed_.begin(), doomed_.end(), std::greater<int>());
  doomed_.erase(std::unique(doomed_.begin(), doomed_.end()), doomed_.end());
  for (int i : doomed_) {
    atom->avec->copy(atom->nlocal - 1, i, 1);
    atom->nlocal--;
  }
  doomed_.clear();
  ncreated_ = 0;
  atom->natoms += all[0] - all[1];
  factor_->count_entities(all[0] - all[1]);
  if (atom->map_style) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
  return all[0];
}
