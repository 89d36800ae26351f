/* liggghts-mcg: create and delete entities in a fix's pre_exchange.  GPL-2.0-or-later.

   The one place that touches LIGGGHTS' atom arrays for refinement and coarsening, so that
   every new entity is correct at birth: type, mask (groups), mass, density, radius,
   velocities, image, factor, every other fix property/atom value inherited (copied from the
   parent, or the mass-weighted mean of the partners), create_attribute fixes initialised;
   tags, natoms and the atom map set collectively once all ranks are done. */
#ifndef MCG_ENTITIES_H
#define MCG_ENTITIES_H

#include <vector>
#include "pointers.h"

namespace LAMMPS_NS {
class FixMcgFactor;
class FixPropertyAtom;
}

namespace LIGGGHTS_MCG {

using namespace LAMMPS_NS;

class Entities : protected Pointers {
 public:
  Entities(LAMMPS *lmp, FixMcgFactor *factor);

  /* a new entity from parent p: position x, start radius r, factor l, mass m, velocity v,
     angular velocity w; the other properties copied from p. Returns its local index. */
  int create_from(int p, const double *x, double r, double l, double m, const double *v, const double *w);

  /* a new entity from partners a and b (position, image, type of a); properties are the
     mass-weighted mean of a and b, groups the union. Returns its local index. */
  int create_merged(int a, int b, const double *x, double r, double l, const double *v, const double *w);

  /* mark local atom i for deletion (done by finish()) */
  void remove(int i) { doomed_.push_back(i); }

  /* delete the marked atoms; then, collectively, give new atoms tags, fix natoms and the
     map. Every rank must call it. Returns the global number of atoms created. */
  bigint finish();

 private:
  int new_atom(int from, const double *x);
  void assign_tags();
  void inherit(int m, int a, int b, double wa);

  FixMcgFactor *factor_;
  std::vector<FixPropertyAtom *> props_;
  std::vector<int> doomed_;
  int ncreated_;
};

}  // namespace LIGGGHTS_MCG

#endif
