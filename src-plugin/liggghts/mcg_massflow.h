/* liggghts-mcg: what the MCG fixes read from fix massflow/mesh.  GPL-2.0-or-later.

   An outlet with 'delete_atoms yes' marks the atoms it counted (post_integrate) and deletes
   them at the next exchange (pre_exchange). The MCG fixes must neither refine nor bundle a
   marked atom (the outlet would then look up a tag that no longer exists), and must count
   the deletions without calling compute_vector(), which restarts the outlet's rate window.
   Both are protected members; a pointer to member formed in a derived class reads them
   without patching LIGGGHTS and without constructing anything. */
#ifndef MCG_MASSFLOW_H
#define MCG_MASSFLOW_H

#include <cstring>
#include <vector>

#include "fix_massflow_mesh.h"
#include "modify.h"

namespace LIGGGHTS_MCG {

class MassflowView : public LAMMPS_NS::FixMassflowMesh {
 public:
  static bool deletes(const LAMMPS_NS::FixMassflowMesh *f) { return f->*(&MassflowView::delete_atoms_); }
  // tags of local atoms counted and marked for deletion at the next exchange
  static const std::vector<int> &marked(const LAMMPS_NS::FixMassflowMesh *f)
  {
    return f->*(&MassflowView::atom_tags_delete_);
  }
  // the same list, to hand back the marks a restart file kept (FixMcgFactor::setup)
  static std::vector<int> &marked_list(LAMMPS_NS::FixMassflowMesh *f) { return f->*(&MassflowView::atom_tags_delete_); }
  // particles deleted so far (global)
  static double deleted(const LAMMPS_NS::FixMassflowMesh *f) { return f->*(&MassflowView::nparticles_deleted_); }

  // every massflow/mesh fix of the run
  static std::vector<LAMMPS_NS::FixMassflowMesh *> all(LAMMPS_NS::Modify *modify)
  {
    std::vector<LAMMPS_NS::FixMassflowMesh *> v;
    for (int k = 0; k < modify->nfix; ++k)
      if (std::strcmp(modify->fix[k]->style, "massflow/mesh") == 0)
        v.push_back(static_cast<LAMMPS_NS::FixMassflowMesh *>(modify->fix[k]));
    return v;
  }

 private:
  MassflowView();  // never made
};

}  // namespace LIGGGHTS_MCG

#endif
