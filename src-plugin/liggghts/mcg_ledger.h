/* liggghts-mcg: the count of entities that must be there, and the outlets' deletions.
   GPL-2.0-or-later, as LIGGGHTS.

   LIGGGHTS' exchange resets atom->natoms to the atoms it kept, and its thermo check ignores
   losses by default, so fix mcg/factor keeps its own count: the atoms at the run's set-up,
   plus those inserted since (atoms without a factor yet), plus what the MCG fixes created
   less what they removed, less what the outlets deleted (fix massflow/mesh delete_atoms yes).
   Fewer atoms than that were lost: an error (or a warning, 'lost warn') naming up to five of
   them, noted outside a fixed ('f') face of the box before the exchange.

   Of what the deleting outlets take, the ledger keeps the mass and the part of it that left
   still shrunk (below its regular size: growth had not finished), counted before the exchange
   that deletes it; fix mcg/factor reports the share and warns where it is large (see
   FixMcgFactor::report_exits for the usual causes).

   The ledger also carries across a restart what a deleting outlet had counted but not yet
   deleted (fix massflow/mesh does not keep it), so that a continued run deletes those atoms
   at its first exchange as the uninterrupted run does. */
#ifndef MCG_LEDGER_H
#define MCG_LEDGER_H

#include <string>
#include <utility>
#include <vector>

#include "lmptype.h"
#include "atom.h"
#include "pointers.h"

#include "mcg_massflow.h"

namespace LAMMPS_NS {
class FixMassflowMesh;
}

namespace LIGGGHTS_MCG {

class EntityLedger : protected LAMMPS_NS::Pointers {
 public:
  explicit EntityLedger(LAMMPS_NS::LAMMPS *lmp) : Pointers(lmp) {}

  void set_lost_is_error(bool e) { lost_error_ = e; }
  // at init: the outlets that delete atoms
  void find_outlets(const LAMMPS_NS::Fix *factor_fix);
  const std::vector<LAMMPS_NS::FixMassflowMesh *> &outlets() const { return outlets_; }

  // before each exchange: the local atoms outside a fixed face of the box (factor l per atom)
  void note_leaving(const double *l);
  // before each exchange: of the atoms the deleting outlets marked (they go in this exchange),
  // the mass, and the mass and number of those below their regular radius
  // (shrunk(i): true for a local atom still growing). Counted only where every deleting outlet
  // comes after fix mcg/factor (`counts_exits()`): an outlet before it deletes first.
  template <class Shrunk> void note_exits(const Shrunk &shrunk);
  bool counts_exits() const { return counts_exits_; }
  // so far, summed over the ranks (collective): [0] mass the outlets deleted [kg], [1] of it
  // still shrunk [kg], [2] entities deleted still shrunk
  void exits(double out[3]) const;
  // restart: the sums go on from rank 0's share
  void set_exits(const double in[3]);
  // the MCG fixes report the net change of the atom count they made (global)
  void count_created(LAMMPS_NS::bigint net) { created_ += net; }
  // after each exchange (collective): `inserted` atoms born since (global), `present` now;
  // at set-up the count starts again from `present`
  void check(bool setup, LAMMPS_NS::bigint inserted, LAMMPS_NS::bigint present);

  // restart: the outlets' marks, appended to / read from fix mcg/factor's record
  // (collective: the marks are gathered to rank 0)
  void pack_marks(std::vector<double> &buf) const;
  // reads the marks at d[k...], returns the index past them
  std::size_t unpack_marks(const double *d, std::size_t k);
  // in the first run after read_restart: the marks go back to their outlets
  void restore_marks();

 private:
  double outlet_deletions() const;

  static const int MAX_NAMED = 5;  // lost entities named in the report
  bool lost_error_ = true;
  std::vector<LAMMPS_NS::FixMassflowMesh *> outlets_;
  LAMMPS_NS::bigint expected_ = -1;  // atoms there should be
  LAMMPS_NS::bigint created_ = 0;    // net atoms made by the MCG fixes since the last check
  double deleted_by_outlets_ = 0.0;  // atoms the outlets had deleted at the last check
  std::vector<double> leaving_;      // tag, x, y, z, factor of atoms outside a fixed face
  std::vector<std::pair<std::string, std::vector<int>>> restart_marks_;  // by outlet ID
  bool counts_exits_ = true;         // every deleting outlet comes after fix mcg/factor
  double exits_[3] = {0.0, 0.0, 0.0};  // this rank's share of exits()
};

template <class Shrunk> void EntityLedger::note_exits(const Shrunk &shrunk)
{
  if (!counts_exits_) return;
  for (LAMMPS_NS::FixMassflowMesh *f : outlets_)
    for (int tag : MassflowView::marked(f)) {
      const int i = atom->map(tag);
      if (i < 0 || i >= atom->nlocal) continue;
      exits_[0] += atom->rmass[i];
      if (shrunk(i)) {
        exits_[1] += atom->rmass[i];
        exits_[2] += 1.0;
      }
    }
}

}  // namespace LIGGGHTS_MCG

#endif
