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
#include "fix_scalar_transport_equation.h"
#include "modify.h"

using namespace LIGGGHTS_MCG;

namespace {

/* a transport equation's flux and source IDs and whether it has a capacity: protected
   members, read through pointers to member formed in a derived class (nothing is made) */
class TransportView : public FixScalarTransportEquation {
 public:
  static const char *flux(const FixScalarTransportEquation *f) { return f->*(&TransportView::flux_name); }
  static const char *source(const FixScalarTransportEquation *f) { return f->*(&TransportView::source_name); }
  static bool capacity(const FixScalarTransportEquation *f) { return f->*(&TransportView::capacity_flag) != 0; }

 private:
  TransportView();  // never made
};

// the values of property p of local atom i, and how many
inline double *values(FixPropertyAtom *p, int i)
{
  return p->size_peratom_cols == 0 ? &p->vector_atom[i] : p->array_atom[i];
}
inline int ncols(const FixPropertyAtom *p) { return p->size_peratom_cols == 0 ? 1 : p->size_peratom_cols; }

}  // namespace

std::vector<InheritedProperty> LIGGGHTS_MCG::classify_properties(LAMMPS *lmp, FixMcgFactor *factor,
                                                                 const std::vector<std::string> &user_extensive)
{
  Modify *const modify = lmp->modify;
  mcg::InheritRules rules = mcg::liggghts_rules();
  for (int k = 0; k < modify->nfix; ++k) {
    Fix *f = modify->fix[k];
    if (strncmp(f->style, "wall/gran", 9) == 0) {
      rules.add_wall(f->id);
    } else if (strcmp(f->style, "massflow/mesh") == 0) {
      rules.add_massflow(f->id);
    } else if (strcmp(f->style, "massflow/mesh/sieve") == 0) {
      rules.add_massflow(f->id);
      rules.add_sieve(f->id);
    } else if (strcmp(f->style, "transportequation/scalar") == 0) {
      const FixScalarTransportEquation *t = static_cast<FixScalarTransportEquation *>(f);
      rules.add_transport(TransportView::flux(t), TransportView::source(t), TransportView::capacity(t));
    }
  }
  rules.user_extensive = user_extensive;

  char msg[400];
  for (const std::string &id : user_extensive) {
    Fix *f = modify->find_fix_id(id.c_str());
    if (!f) {
      snprintf(msg, sizeof msg, "keyword 'extensive': there is no fix property/atom with ID '%s'", id.c_str());
      lmp->error->fix_error(FLERR, factor, msg);
    }
    if (strcmp(f->style, "property/atom") != 0) {
      snprintf(msg, sizeof msg, "keyword 'extensive': '%s' is a fix %s, not a fix property/atom", id.c_str(), f->style);
      lmp->error->fix_error(FLERR, factor, msg);
    }
    if (f == (Fix *)factor->property()) {
      snprintf(msg, sizeof msg, "keyword 'extensive': '%s' is the CG factor itself", id.c_str());
      lmp->error->fix_error(FLERR, factor, msg);
    }
    if (rules.classify(id, static_cast<FixPropertyAtom *>(f)->get_internal()) == mcg::Inherit::Reset) {
      snprintf(msg, sizeof msg, "keyword 'extensive': '%s' is LIGGGHTS bookkeeping, which new entities get at its "
               "default value; it cannot be declared extensive", id.c_str());
      lmp->error->fix_error(FLERR, factor, msg);
    }
  }

  std::vector<InheritedProperty> out;
  for (int k = 0; k < modify->nfix; ++k) {
    Fix *f = modify->fix[k];
    if (strcmp(f->style, "property/atom") != 0) continue;
    if (f == (Fix *)factor->property()) continue;
    FixPropertyAtom *p = static_cast<FixPropertyAtom *>(f);
    const InheritedProperty q = {p, rules.classify(p->id, p->get_internal())};
    out.push_back(q);
  }
  return out;
}

Entities::Entities(LAMMPS *lmp, FixMcgFactor *factor) :
  Pointers(lmp), factor_(factor), props_(factor->inherited()), ncreated_(0)
{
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
  for (const InheritedProperty &q : props_) {
    const int n = ncols(q.fix);
    double *const out = values(q.fix, m);
    if (!q.fix->create_attribute) std::fill(out, out + n, 0.0);  // no default of its own
    mcg::inherit_child(q.rule, values(q.fix, p), mass, atom->rmass[p], out, n);
  }
  return m;
}

int Entities::record_size() const
{
  int n = Record::FIXED;
  for (const InheritedProperty &q : props_) n += ncols(q.fix);
  return n;
}

void Entities::pack_record(int i, double *buf) const
{
  buf[0] = atom->rmass[i];
  for (int d = 0; d < 3; ++d) {
    buf[1 + d] = atom->v[i][d];
    buf[4 + d] = atom->omega[i][d];
  }
  buf[7] = (double)atom->mask[i];  // an int: exact in a double
  buf[8] = atom->density_flag ? atom->density[i] : 0.0;
  double *p = buf + Record::FIXED;
  for (const InheritedProperty &q : props_) {
    const int n = ncols(q.fix);
    std::copy(values(q.fix, i), values(q.fix, i) + n, p);
    p += n;
  }
}

int Entities::create_merged(int a, int b, const double *x, double r, double l, const double *v, const double *w)
{
  std::vector<double> rec(record_size());
  pack_record(b, rec.data());
  return create_merged(a, rec.data(), x, r, l, v, w);
}

int Entities::create_merged(int a, const double *brec, const double *x, double r, double l, const double *v,
                            const double *w)
{
  const Record B(brec);
  const double ma = atom->rmass[a], mb = B.mass();
  const int m = new_atom(a, x);
  atom->mask[m] = atom->mask[a] | B.mask();
  if (atom->density_flag) atom->density[m] = (ma * atom->density[a] + mb * B.density()) / (ma + mb);
  atom->radius[m] = r;
  atom->rmass[m] = ma + mb;
  for (int d = 0; d < 3; ++d) {
    atom->v[m][d] = v[d];
    atom->omega[m][d] = w[d];
  }
  factor_->factor()[m] = factor_->snap(l);
  const double *pb = brec + Record::FIXED;
  for (const InheritedProperty &q : props_) {
    const int n = ncols(q.fix);
    double *const out = values(q.fix, m);
    if (!q.fix->create_attribute) std::fill(out, out + n, 0.0);  // no default of its own
    mcg::inherit_merged(q.rule, values(q.fix, a), pb, ma, mb, out, n);
    pb += n;
  }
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
