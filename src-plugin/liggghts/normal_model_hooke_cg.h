/* liggghts-mcg: CG-aware linear spring-dashpot normal model.  GPL-2.0-or-later.

   pair_style gran model hooke/cg scaling l2|l3|sds|sds-fric|off [mixing restitution|params]
                  [tangential_damping on|off] [limitForce on|off] [timestep_fraction f]
                  tangential history/cg ...

   kn, kt per type pair for primary particles (property/global peratomtypepair 'kn', 'kt'),
   damping from 'coefficientRestitution' and the effective mass of the actual pair, scaled
   per entity factor (fix mcg/factor) by the chosen law; see doc/gran_model_hooke_cg.txt. */
#ifdef NORMAL_MODEL
NORMAL_MODEL(HOOKE_CG,hooke/cg,20)
#else
#ifndef NORMAL_MODEL_HOOKE_CG_H_
#define NORMAL_MODEL_HOOKE_CG_H_

#include <cmath>
#include "contact_models.h"
#include "normal_model_base.h"
#include "mcg_contact_table.h"
#include "mcg_settings.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class NormalModel<HOOKE_CG> : public NormalModelBase {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c) :
    NormalModelBase(lmp, hsetup, c), table_(lmp, c->is_wall()), cmb_(c),
    wall_id_(c->is_wall() ? LIGGGHTS_MCG::wall_fix_id(hsetup) : NULL),
    caller_(LIGGGHTS_MCG::model_caller("model hooke/cg", hsetup, c->is_wall())),
    scaling_(mcg::Scaling::Off), mixing_(mcg::Mixing::Restitution), tangential_damping_(true), limit_force_(false),
    dt_fraction_(0.1)
  {}

  void registerSettings(Settings &settings)
  {
    LIGGGHTS_MCG::register_scaling(settings, scaling_);
    LIGGGHTS_MCG::register_mixing(settings, mixing_);
    settings.registerOnOff("tangential_damping", tangential_damping_, true);
    settings.registerOnOff("limitForce", limit_force_, false);
    settings.registerDoubleSetting("timestep_fraction", dt_fraction_, 0.1);
  }

  inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry)
  {
    if (!(dt_fraction_ > 0.0 && dt_fraction_ <= 1.0)) {
      char msg[200];
      snprintf(msg, sizeof msg, "%s: timestep_fraction must lie in (0, 1], got %g", caller_.c_str(), dt_fraction_);
      error->all(FLERR, msg);
    }
    // friction scaling lives in the tangential model: stock 'history' would not apply it
    if (scaling_ == mcg::Scaling::SDSFric && cmb_->get_history_offset("mcg_tangential_history_cg") < 0)
      error->all(FLERR, (caller_ + ": 'scaling sds-fric' scales the friction coefficient: use 'tangential history/cg'").c_str());
    table_.connect(registry, scaling_, dt_fraction_, caller_.c_str(), true, mixing_, wall_id_);
  }

  inline double stressStrainExponent() { return 1.; }

  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
  {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;

    const mcg::ContactCoeffs &c = sidata.is_wall ? table_.wall(sidata.itype, sidata.jtype, sidata.i)
                                                 : table_.pair(sidata.itype, sidata.jtype, sidata.i, sidata.j);
    const double sqrt_meff = std::sqrt(sidata.meff);
    const double gamman = c.cn * sqrt_meff;
    const double gammat = tangential_damping_ ? c.ct * sqrt_meff : 0.0;

    double Fn = c.kn * sidata.deltan - gamman * sidata.vn;
    if (limit_force_ && Fn < 0.0) Fn = 0.0;

    sidata.Fn = Fn;
    sidata.kn = c.kn;
    sidata.kt = c.kt;
    sidata.gamman = gamman;
    sidata.gammat = gammat;

    LIGGGHTS_MCG::add_normal_force(sidata, i_forces, j_forces, Fn);
  }

  void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &)
  {
    if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_NORMAL_MODEL;
  }
  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &)
  {
    // after the fixes' pre_force: growth gives the atoms their radii back after a build
    // (lists at the regular radii, fix mcg/factor)
    if (!cmb_->is_wall()) table_.before_pair_forces();
    table_.refresh();
  }
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

 private:
  LIGGGHTS_MCG::ContactTable table_;
  ContactModelBase *cmb_;
  const char *wall_id_;  // the wall fix's ID (NULL for the pair style)
  std::string caller_;  // "model hooke/cg" or "model hooke/cg (wall, fix ID)": messages name it
  mcg::Scaling scaling_;
  mcg::Mixing mixing_;
  bool tangential_damping_;
  bool limit_force_;
  double dt_fraction_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // NORMAL_MODEL_HOOKE_CG_H_
#endif
