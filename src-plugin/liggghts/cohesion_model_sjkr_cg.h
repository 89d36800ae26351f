/* liggghts-mcg: simplified JKR cohesion with the cohesion energy density scaled per entity
   factor.  GPL-2.0-or-later, as LIGGGHTS.

   pair_style gran model hooke/cg|hertz/cg tangential history/cg cohesion sjkr/cg
                  scaling l2|l3|sds|sds-fric|off [tangential_reduce on|off]

   LIGGGHTS' cohesion sjkr (F = k A, A the intersection area of the two spheres, or of the
   sphere and the wall) with k, the cohesion energy density (cohesionEnergyDensity per type
   pair), taken per (factor pair, type pair) from a table built when a level appears:
   k_p under l2, l^2 k_p under l3 and sds (physics/cohesion_scaling.h), the mean of the two
   same-factor values for a mixed pair, and the actual pair's radii in A; see
   doc/gran_cohesion_sjkr_cg.txt. */
#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_SJKR_CG,sjkr/cg,21)
#else
#ifndef COHESION_MODEL_SJKR_CG_H_
#define COHESION_MODEL_SJKR_CG_H_

#include <cmath>
#include "contact_models.h"
#include "cohesion_model_base.h"
#include "mcg_contact_table.h"
#include "mcg_settings.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class CohesionModel<COHESION_SJKR_CG> : public CohesionModelBase {
 public:
  CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c) :
    CohesionModelBase(lmp, hsetup, c), table_(lmp, c->is_wall()),
    caller_(LIGGGHTS_MCG::model_caller("cohesion sjkr/cg", hsetup, c->is_wall())), scaling_(mcg::Scaling::Off),
    tangential_reduce_(false)
  {}

  void registerSettings(Settings &settings)
  {
    LIGGGHTS_MCG::register_scaling(settings, scaling_);
    settings.registerOnOff("tangential_reduce", tangential_reduce_, false);
  }

  inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry)
  {
    table_.connect(registry, scaling_, 1.0, caller_.c_str(), false, mcg::Mixing::Restitution, NULL,
                   LIGGGHTS_MCG::ContactLaw::Cohesion);
  }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
  {
    const double r = sidata.r, ri = sidata.radi, rj = sidata.radj;
    double area, k;
    if (sidata.is_wall) {
      area = (ri * ri - r * r) * M_PI * sidata.area_ratio;  // as LIGGGHTS' sjkr
      k = table_.cohesion_wall(sidata.itype, sidata.jtype, sidata.i);
    } else {
      area = -M_PI / 4 * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) / (r * r);
      k = table_.cohesion_pair(sidata.itype, sidata.jtype, sidata.i, sidata.j);
    }
    const double Fn_coh = -k * area;
    if (tangential_reduce_) sidata.Fn += Fn_coh;
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;

    LIGGGHTS_MCG::add_normal_force(sidata, i_forces, j_forces, Fn_coh);
  }

  inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) { table_.refresh(); }
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

  void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &)
  {
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
  }

 private:
  LIGGGHTS_MCG::ContactTable table_;
  std::string caller_;  // "cohesion sjkr/cg" or "cohesion sjkr/cg (wall, fix ID)"
  mcg::Scaling scaling_;
  bool tangential_reduce_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // COHESION_MODEL_SJKR_CG_H_
#endif
