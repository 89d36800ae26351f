/* liggghts-mcg: Coulomb friction with tangential history and CG-scaled friction.
   GPL-2.0-or-later, as LIGGGHTS.

   ... tangential history/cg

   The tangential spring kt and damping gamma_t come from the normal model (hooke/cg, hertz/cg); the
   Coulomb limit caps the spring force and the dashpot acts while sticking, as in LIGGGHTS'
   'history' (capping spring and dashpot together, a literal reading of the paper's eq. 4,
   broke momentum conservation in tests with contacts across periodic boundaries, where
   each side keeps its own copy of the contact history). The friction coefficient
   comes from the same per-level table, so that 'scaling sds-fric' applies
   mu_g = mu_p / sqrt(l) (mean of the two same-factor values for mixed contacts). */
#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_HISTORY_CG,history/cg,20)
#else
#ifndef TANGENTIAL_MODEL_HISTORY_CG_H_
#define TANGENTIAL_MODEL_HISTORY_CG_H_

#include <cmath>
#include "contact_models.h"
#include "tangential_model_base.h"
#include "update.h"
#include "mcg_contact_table.h"
#include "mcg_settings.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class TangentialModel<TANGENTIAL_HISTORY_CG> : public TangentialModelBase {
 public:
  TangentialModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c) :
    TangentialModelBase(lmp, hsetup, c), table_(lmp, c->is_wall()),
    caller_(LIGGGHTS_MCG::model_caller("tangential history/cg", hsetup, c->is_wall())), scaling_(mcg::Scaling::Off)
  {
    history_offset_ = hsetup->add_history_value("shearx", "1");
    hsetup->add_history_value("sheary", "1");
    hsetup->add_history_value("shearz", "1");
    // lets hooke/cg know that friction scaling is applied here
    c->add_history_offset("mcg_tangential_history_cg", history_offset_);
  }

  inline void registerSettings(Settings &settings) { LIGGGHTS_MCG::register_scaling(settings, scaling_); }
  inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  inline void connectToProperties(PropertyRegistry &registry)
  {
    table_.connect(registry, scaling_, 1.0, caller_.c_str(), false, mcg::Mixing::Restitution, NULL,
                   LIGGGHTS_MCG::ContactLaw::Friction);
  }

  inline void surfacesIntersect(const SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
  {
    const double enx = sidata.en[0], eny = sidata.en[1], enz = sidata.en[2];
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;

    double *const shear = &sidata.contact_history[history_offset_];
    if (sidata.computeflag && sidata.shearupdate) {
      const double dt = update->dt;
      shear[0] += sidata.vtr1 * dt;
      shear[1] += sidata.vtr2 * dt;
      shear[2] += sidata.vtr3 * dt;
      // rotate the shear displacement into the current tangent plane
      const double rsht = shear[0] * enx + shear[1] * eny + shear[2] * enz;
      shear[0] -= rsht * enx;
      shear[1] -= rsht * eny;
      shear[2] -= rsht * enz;
    }
    const double kt = sidata.kt;
    const double xmu = sidata.is_wall ? table_.wall(sidata.itype, sidata.jtype, sidata.i).mu
                                      : table_.pair(sidata.itype, sidata.jtype, sidata.i, sidata.j).mu;

    // Coulomb friction on the spring force (as LIGGGHTS' 'history'): sliding caps the spring
    // at mu |F_n| and keeps the displacement consistent with it; the dashpot acts while sticking
    const double shrmag = std::sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
    double Ft1 = -kt * shear[0];
    double Ft2 = -kt * shear[1];
    double Ft3 = -kt * shear[2];
    const double Ft_shear = kt * shrmag;
    const double Ft_friction = xmu * std::fabs(sidata.Fn);
    if (Ft_shear > Ft_friction) {
      if (shrmag != 0.0) {
        const double ratio = Ft_friction / Ft_shear;
        Ft1 *= ratio;
        Ft2 *= ratio;
        Ft3 *= ratio;
        if (sidata.computeflag && sidata.shearupdate) {
          shear[0] = -Ft1 / kt;
          shear[1] = -Ft2 / kt;
          shear[2] = -Ft3 / kt;
        }
      } else
        Ft1 = Ft2 = Ft3 = 0.0;
    } else {
      const double gammat = sidata.gammat;
      Ft1 -= gammat * sidata.vtr1;
      Ft2 -= gammat * sidata.vtr2;
      Ft3 -= gammat * sidata.vtr3;
    }

    const double tor1 = eny * Ft3 - enz * Ft2;
    const double tor2 = enz * Ft1 - enx * Ft3;
    const double tor3 = enx * Ft2 - eny * Ft1;

    if (sidata.is_wall) {
      const double a = sidata.area_ratio;
      i_forces.delta_F[0] += Ft1 * a;
      i_forces.delta_F[1] += Ft2 * a;
      i_forces.delta_F[2] += Ft3 * a;
      i_forces.delta_torque[0] -= sidata.cri * tor1 * a;
      i_forces.delta_torque[1] -= sidata.cri * tor2 * a;
      i_forces.delta_torque[2] -= sidata.cri * tor3 * a;
    } else {
      i_forces.delta_F[0] += Ft1;
      i_forces.delta_F[1] += Ft2;
      i_forces.delta_F[2] += Ft3;
      j_forces.delta_F[0] -= Ft1;
      j_forces.delta_F[1] -= Ft2;
      j_forces.delta_F[2] -= Ft3;
      i_forces.delta_torque[0] -= sidata.cri * tor1;
      i_forces.delta_torque[1] -= sidata.cri * tor2;
      i_forces.delta_torque[2] -= sidata.cri * tor3;
      j_forces.delta_torque[0] -= sidata.crj * tor1;
      j_forces.delta_torque[1] -= sidata.crj * tor2;
      j_forces.delta_torque[2] -= sidata.crj * tor3;
    }
  }

  inline void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &)
  {
    // contact broken: reset the shear displacement
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
    if (scdata.contact_history) {
      double *const shear = &scdata.contact_history[history_offset_];
      shear[0] = shear[1] = shear[2] = 0.0;
    }
  }
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  LIGGGHTS_MCG::ContactTable table_;
  std::string caller_;  // "tangential history/cg" or "... (wall, fix ID)": messages name it
  mcg::Scaling scaling_;
  int history_offset_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // TANGENTIAL_MODEL_HISTORY_CG_H_
#endif
