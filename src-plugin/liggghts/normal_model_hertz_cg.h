/* liggghts-mcg: CG-aware Hertz normal model.  GPL-2.0-or-later.

   pair_style gran model hertz/cg scaling l2|l3|sds|sds-fric|off [tangential_damping on|off]
                  [limitForce on|off] [timestep_fraction f] [check_velocity v]
                  tangential history/cg ...

   LIGGGHTS' Hertz contact (model hertz: youngsModulus and poissonsRatio per type,
   coefficientRestitution and coefficientFriction per type pair) with the modulus, the
   restitution and the friction scaled per entity factor (fix mcg/factor) by the chosen law,
   read from the per-level table (physics/hertz_scaling.h), and the effective radius and mass
   of the actual pair; see doc/gran_model_hertz_cg.txt. */
#ifdef NORMAL_MODEL
NORMAL_MODEL(HERTZ_CG,hertz/cg,21)
#else
#ifndef NORMAL_MODEL_HERTZ_CG_H_
#define NORMAL_MODEL_HERTZ_CG_H_

#include <cmath>
#include "contact_models.h"
#include "normal_model_base.h"
#include "mcg_contact_table.h"
#include "mcg_settings.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class NormalModel<HERTZ_CG> : public NormalModelBase {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *c) :
    NormalModelBase(lmp, hsetup, c), table_(lmp, c->is_wall()), cmb_(c),
    wall_id_(c->is_wall() ? LIGGGHTS_MCG::wall_fix_id(hsetup) : NULL),
    caller_(LIGGGHTS_MCG::model_caller("model hertz/cg", hsetup, c->is_wall())), scaling_(mcg::Scaling::Off),
    tangential_damping_(true), limit_force_(false), dt_fraction_(0.1), v_check_(1.0)
  {}

  void registerSettings(Settings &settings)
  {
    LIGGGHTS_MCG::register_scaling(settings, scaling_);
    settings.registerOnOff("tangential_damping", tangential_damping_, true);
    settings.registerOnOff("limitForce", limit_force_, false);
    settings.registerDoubleSetting("timestep_fraction", dt_fraction_, 0.1);
    settings.registerDoubleSetting("check_velocity", v_check_, 1.0);
  }

  inline void postSettings(IContactHistorySetup *, ContactModelBase *) {}

  void connectToProperties(PropertyRegistry &registry)
  {
    char msg[240];
    if (!(dt_fraction_ > 0.0 && dt_fraction_ <= 1.0)) {
      snprintf(msg, sizeof msg, "%s: timestep_fraction must lie in (0, 1], got %g", caller_.c_str(), dt_fraction_);
      error->all(FLERR, msg);
    }
    if (!(v_check_ > 0.0)) {
      snprintf(msg, sizeof msg, "%s: check_velocity must be > 0 (m/s), got %g", caller_.c_str(), v_check_);
      error->all(FLERR, msg);
    }
    if (scaling_ == mcg::Scaling::SDSFric && cmb_->get_history_offset("mcg_tangential_history_cg") < 0)
      error->all(FLERR, (caller_ + ": 'scaling sds-fric' scales the friction coefficient: use 'tangential history/cg'").c_str());
    table_.connect(registry, scaling_, dt_fraction_, caller_.c_str(), true, mcg::Mixing::Restitution, wall_id_,
                   LIGGGHTS_MCG::ContactLaw::Hertz, v_check_);
  }

  inline double stressStrainExponent() { return 1.5; }

  inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
  {
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;

    const mcg::HertzCoeffs &c = sidata.is_wall ? table_.hertz_wall(sidata.itype, sidata.jtype, sidata.i)
                                               : table_.hertz_pair(sidata.itype, sidata.jtype, sidata.i, sidata.j);
    const double reff = sidata.is_wall ? sidata.radi : sidata.radi * sidata.radj / (sidata.radi + sidata.radj);
    const double sqrtval = std::sqrt(reff * sidata.deltan);
    const double Sn = 2.0 * c.Estar * sqrtval;
    const double St = 8.0 * c.Gstar * sqrtval;
    const double kn = 2.0 / 3.0 * Sn;  // (4/3) E* sqrt(R* delta): F = kn delta
    const double gamman = c.damp * std::sqrt(Sn * sidata.meff);
    const double gammat = tangential_damping_ ? c.damp * std::sqrt(St * sidata.meff) : 0.0;

    double Fn = kn * sidata.deltan - gamman * sidata.vn;
    if (limit_force_ && Fn < 0.0) Fn = 0.0;

    sidata.Fn = Fn;
    sidata.kn = kn;
    sidata.kt = St;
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
  std::string caller_;  // "model hertz/cg" or "model hertz/cg (wall, fix ID)": messages name it
  mcg::Scaling scaling_;
  bool tangential_damping_;
  bool limit_force_;
  double dt_fraction_;
  double v_check_;  // the impact speed at which the time step is checked against the collision time
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif  // NORMAL_MODEL_HERTZ_CG_H_
#endif
