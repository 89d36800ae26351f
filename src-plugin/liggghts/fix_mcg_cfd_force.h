/* liggghts-mcg: the particle side of the in-process DEM-CFD coupling.  GPL-2.0-or-later.

   fix ID all mcg/cfd/force

   Holds the fluid force per unit mass of every atom in a per-atom property 'mcgCfdAcc' (a
   fix property/atom vector: exchange and restart come with it) and adds mass x it to the
   atom's force each step (post_force). The CFD solver (src-plugin/cfd) writes the property
   once per coupling interval; between two writes it is held, as in CFDEM's coupling. Per
   unit mass, because atoms created by the MCG zones inherit property values (copied to
   children, mass-weighted on merges): their force then stays their mass share until the
   next coupling gives them their own.
   Global vector (f_ID[1..3]): the total force added in the current step [N].
*/
#ifdef FIX_CLASS

FixStyle(mcg/cfd/force,FixMcgCfdForce)

#else

#ifndef LMP_FIX_MCG_CFD_FORCE_H
#define LMP_FIX_MCG_CFD_FORCE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixMcgCfdForce : public Fix {
 public:
  FixMcgCfdForce(class LAMMPS *, int, char **);
  void post_create();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  double compute_vector(int);

  /* the per-atom force per unit mass [nlocal][3] the coupling writes */
  double **acceleration_array();

 private:
  class FixPropertyAtom *fix_force_;
  double total_[3];
  bigint total_step_;  // step the total was last summed at
};

}  // namespace LAMMPS_NS

#endif
#endif
