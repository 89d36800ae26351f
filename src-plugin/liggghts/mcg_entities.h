/* liggghts-mcg: create and delete entities in a fix's pre_exchange.  GPL-2.0-or-later.

   The one place that touches LIGGGHTS' atom arrays for refinement and coarsening, so that
   every new entity is correct at birth: type, mask (groups), mass, density, radius,
   velocities, image, factor, every other fix property/atom value inherited by its rule
   (physics/inherit.h: intensive ones copied from the parent or the mass-weighted mean of the
   partners, extensive ones split by mass or summed, LIGGGHTS' bookkeeping left at its
   default), create_attribute fixes initialised; tags, natoms and the atom map set
   collectively once all ranks are done. */
#ifndef MCG_ENTITIES_H
#define MCG_ENTITIES_H

#include <string>
#include <vector>
#include "pointers.h"
#include "inherit.h"

namespace LAMMPS_NS {
class FixMcgFactor;
class FixPropertyAtom;
}

namespace LIGGGHTS_MCG {

using namespace LAMMPS_NS;

/* a fix property/atom new entities inherit, and its rule */
struct InheritedProperty {
  FixPropertyAtom *fix;
  mcg::Inherit rule;
};

/* the rule of every fix property/atom of the run but the factor's own: LIGGGHTS' own IDs
   (mcg::liggghts_rules() and the IDs its wall/gran, massflow/mesh and transportequation/scalar
   fixes derive), and the IDs user_extensive declares extensive. Called at fix mcg/factor's
   init; an ID of user_extensive that names no fix property/atom, or LIGGGHTS bookkeeping, is
   an error of that fix. */
std::vector<InheritedProperty> classify_properties(LAMMPS *lmp, FixMcgFactor *factor,
                                                   const std::vector<std::string> &user_extensive);

/* read access to a packed entity record (Entities::pack_record) */
class Record {
 public:
  enum { FIXED = 9 };  // mass, v[3], omega[3], mask, density; then the properties
  explicit Record(const double *r) : r_(r) {}
  double mass() const { return r_[0]; }
  const double *v() const { return r_ + 1; }
  const double *omega() const { return r_ + 4; }
  int mask() const { return (int)r_[7]; }
  double density() const { return r_[8]; }

 private:
  const double *r_;
};

class Entities : protected Pointers {
 public:
  Entities(LAMMPS *lmp, FixMcgFactor *factor);

  /* a new entity from parent p: position x, start radius r, factor l, mass m, velocity v,
     angular velocity w; the other properties inherited from p (an extensive one: its share
     m / m_p). Returns its local index. */
  int create_from(int p, const double *x, double r, double l, double m, const double *v, const double *w);

  /* a new entity from partners a and b (position, image, type of a); properties inherited
     from a and b (intensive: the mass-weighted mean, extensive: the sum), groups the union.
     Returns its local index. */
  int create_merged(int a, int b, const double *x, double r, double l, const double *v, const double *w);

  /* the same, partner b given by its record (pack_record(), possibly made on another rank) */
  int create_merged(int a, const double *brec, const double *x, double r, double l, const double *v, const double *w);

  /* what a merge needs of an entity that may live on another rank: mass, velocity, angular
     velocity, groups, density and every inherited property, record_size() numbers */
  int record_size() const;
  void pack_record(int i, double *buf) const;

  /* mark local atom i for deletion (done by finish()) */
  void remove(int i) { doomed_.push_back(i); }

  /* delete the marked atoms; then, collectively, give new atoms tags, fix natoms and the
     map. Every rank must call it. Returns the global number of atoms created. */
  bigint finish();

 private:
  int new_atom(int from, const double *x);
  void assign_tags();
  FixMcgFactor *factor_;
  const std::vector<InheritedProperty> &props_;  // classified at the factor's init
  std::vector<int> doomed_;
  int ncreated_;
};

}  // namespace LIGGGHTS_MCG

#endif
