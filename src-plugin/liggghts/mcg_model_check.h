/* liggghts-mcg: do the contact models in use scale every entity's contacts?  GPL-2.0-or-later.

   Entities with a factor other than 1 need a CG-aware contact model (hooke/cg) in the pair
   style and in every granular wall, all with the same scaling law: a stock model would
   compute their contacts unscaled, and two laws would give one grain two stiffnesses. Checked
   by fix mcg/factor at the start of each run and whenever a factor level appears. */
#ifndef MCG_MODEL_CHECK_H
#define MCG_MODEL_CHECK_H

#include <map>
#include <string>

#include "cg_scaling.h"
#include "pointers.h"

namespace LIGGGHTS_MCG {

struct ModelLaws {
  bool pair_registered = false;               // the pair style's hooke/cg model connected
  mcg::Scaling pair = mcg::Scaling::Off;      // its law
  std::map<std::string, mcg::Scaling> walls;  // wall fix ID -> law of its hooke/cg model
};

/* error->all naming the command when an entity factor other than 1 (largest_off_unit, 0 if
   none) meets a stock contact model, or when a wall's law differs from the pair style's */
void check_contact_models(LAMMPS_NS::LAMMPS *lmp, const ModelLaws &laws, double largest_off_unit);

}  // namespace LIGGGHTS_MCG

#endif
