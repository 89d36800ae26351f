/* liggghts-mcg: the two level changes, shared by the zone fixes and fix mcg/adapt.
   GPL-2.0-or-later, as LIGGGHTS.

   Called in a fix's pre_exchange with an Entities object (mcg_entities.h): refine_entity
   replaces one entity by the children of the sibling-free pattern (physics/refine_pattern.h);
   coarsen_candidates pairs the candidates of every rank (physics/pairing.h, the same pairs on
   any number of ranks) and bundles each pair into one grain of factor cbrt(2 n). */
#ifndef MCG_OPERATIONS_H
#define MCG_OPERATIONS_H

#include <mpi.h>
#include <vector>

#include "pairing.h"
#include "pointers.h"

namespace LAMMPS_NS {
class FixMcgFactor;
}

namespace LIGGGHTS_MCG {
using namespace LAMMPS_NS;
class Entities;

struct RefineOptions {
  bool touching = false;         // the earlier pattern whose children touch (comparison runs)
  bool random = false;           // each pattern turned by its own uniform rotation
  unsigned long long seed = 0;   // of that rotation (with the parent's tag and the step)
  bool rigid = false;            // spin rigid: the children move as the parent's rigid body
};

/* replace local entity p (full size, factor above target) by the children of the pattern
   from its factor to target: born shrunk inside its sphere, with its velocity and the
   paper's spin rule at the regular size; p is removed at Entities::finish() */
void refine_entity(LAMMPS *lmp, FixMcgFactor *factor, Entities &e, int p, double target, const RefineOptions &opt);

/* pair the candidates (local indices) of every rank, each with its nearest candidate of the
   same factor and type within search regular diameters, and bundle every pair (collective:
   every rank calls it, with or without candidates), each grain at the place of the partner
   `place` picks (physics/pairing.h). Returns the grains made on this rank. */
int coarsen_candidates(LAMMPS *lmp, FixMcgFactor *factor, Entities &e, const std::vector<int> &candidates, double search,
                       mcg::Placement place = mcg::Placement::Random);

/* every rank's rows of `width` numbers, in rank order, on every rank; from[k]: the rank of row k */
std::vector<double> allgather_rows(MPI_Comm world, const std::vector<double> &mine, int width, std::vector<int> &from);

}  // namespace LIGGGHTS_MCG

#endif
