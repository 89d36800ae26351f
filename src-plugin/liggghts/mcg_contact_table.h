/* liggghts-mcg: per-(factor pair, type pair) contact coefficients.  GPL-2.0-or-later.

   Owned by each CG-aware contact model instance (pair style or one wall fix). Reads the
   primary-particle properties (fix property/global) its contact law needs: the linear
   spring-dashpot of hooke/cg kn, kt (peratomtypepair), the Hertz contact of hertz/cg
   youngsModulus, poissonsRatio (peratomtype), both coefficientRestitution and
   coefficientFriction (peratomtypepair); the friction of tangential history/cg only the
   friction coefficient. It builds the table of scaled coefficients for every factor level
   known to fix mcg/factor, through physics/cg_scaling.h and physics/hertz_scaling.h. The
   table is rebuilt only when a level appears (levels_version), never per contact; then the
   shortest collision time over every pair of levels present (mixed pairs and walls included)
   is reported and the time step checked (the Hertz contact's at the check velocity: its
   duration falls as v^(-1/5)). */
#ifndef MCG_CONTACT_TABLE_H
#define MCG_CONTACT_TABLE_H

#include <cmath>
#include <cstdio>
#include <vector>

#include <string>

#include "atom.h"
#include "contact_interface.h"
#include "fix.h"
#include "mcg_log.h"
#include "comm.h"
#include "error.h"
#include "fix_mcg_factor.h"
#include "fix_property_global.h"
#include "force.h"
#include "modify.h"
#include "pointers.h"
#include "property_registry.h"
#include "update.h"

#include "cg_scaling.h"
#include "cohesion_scaling.h"
#include "growth.h"
#include "hertz_scaling.h"
#include "tolerances.h"

namespace LIGGGHTS_MCG {

using namespace LAMMPS_NS;

/* the fix a wall's contact model belongs to: its history set-up is the fix wall/gran (NULL
   for the pair style's models) */
inline const char *wall_fix_id(LIGGGHTS::IContactHistorySetup *hsetup)
{
  Fix *f = dynamic_cast<Fix *>(hsetup);
  return f ? f->id : NULL;
}

/* how messages name a contact model: "model hooke/cg", or "model hooke/cg (wall, fix ID)" */
inline std::string model_caller(const char *model, LIGGGHTS::IContactHistorySetup *hsetup, bool is_wall)
{
  if (!is_wall) return model;
  const char *id = wall_fix_id(hsetup);
  return std::string(model) + (id ? std::string(" (wall, fix ") + id + ")" : std::string(" (wall)"));
}

/* adds a force F along the contact normal: to i and, with the opposite sign, to j; a wall
   contact scales it by the wall's area ratio (as LIGGGHTS' own models do) */
inline void add_normal_force(const LIGGGHTS::ContactModels::SurfacesIntersectData &sidata,
                             LIGGGHTS::ContactModels::ForceData &i_forces,
                             LIGGGHTS::ContactModels::ForceData &j_forces, double F)
{
  if (sidata.is_wall) {
    const double Fw = F * sidata.area_ratio;
    i_forces.delta_F[0] += Fw * sidata.en[0];
    i_forces.delta_F[1] += Fw * sidata.en[1];
    i_forces.delta_F[2] += Fw * sidata.en[2];
  } else {
    i_forces.delta_F[0] += F * sidata.en[0];
    i_forces.delta_F[1] += F * sidata.en[1];
    i_forces.delta_F[2] += F * sidata.en[2];
    j_forces.delta_F[0] -= F * sidata.en[0];
    j_forces.delta_F[1] -= F * sidata.en[1];
    j_forces.delta_F[2] -= F * sidata.en[2];
  }
}

/* what a table's owner evaluates: the linear spring-dashpot (hooke/cg), the Hertz contact
   (hertz/cg), only the friction coefficient (tangential history/cg), or only the cohesion
   energy density (cohesion sjkr/cg) */
enum class ContactLaw { Linear, Hertz, Friction, Cohesion };

class ContactTable : protected Pointers {
 public:
  ContactTable(LAMMPS *lmp, bool is_wall) :
    Pointers(lmp), is_wall_(is_wall), report_(true), fix_(NULL), nt1_(0), nlev_(0), version_(-1),
    scaling_(mcg::Scaling::Off), mixing_(mcg::Mixing::Restitution), law_(ContactLaw::Linear), dt_fraction_(0.1),
    v_check_(1.0)
  {}

  /* at init: read and check the primary properties; find the factor fix */
  void connect(PropertyRegistry &registry, mcg::Scaling s, double dt_fraction, const char *caller,
               bool report = true, mcg::Mixing mixing = mcg::Mixing::Restitution, const char *wall_id = NULL,
               ContactLaw law = ContactLaw::Linear, double v_check = 1.0)
  {
    report_ = report;
    scaling_ = s;
    mixing_ = mixing;
    law_ = law;
    dt_fraction_ = dt_fraction;
    v_check_ = v_check;
    caller_ = caller;
    const int nt = registry.max_type();
    nt1_ = nt + 1;
    read_primary(registry, nt);

    fix_ = static_cast<FixMcgFactor *>(modify->find_fix_style("mcg/factor", 0));
    if (!fix_ && scaling_ != mcg::Scaling::Off) {
      char msg[300];
      snprintf(msg, sizeof msg,
               "%s: 'scaling %s' needs the per-entity CG factor: define 'fix ID all mcg/factor dp ...' "
               "before the pair style / wall", caller_, mcg::scaling_name(scaling_));
      error->all(FLERR, msg);
    }
    // the normal model's table serves growth; the tables of history/cg and sjkr/cg are companions
    if (fix_ && (law_ == ContactLaw::Linear || law_ == ContactLaw::Hertz))
      fix_->register_cg_model(is_wall_, this, scaling_, wall_id);
    if (fix_ && scaling_ == mcg::Scaling::Off) {
      fix_->require_unit_factor(caller_);  // checked again whenever a level appears
      for (int a = 0; a < fix_->levels().size(); ++a)
        if (std::fabs(fix_->levels().factor(a) - 1.0) > mcg::FACTOR_TOL) {
          char msg[300];
          snprintf(msg, sizeof msg, "%s: 'scaling off' but entities with CG factor %g are present: choose "
                   "scaling l2, l3, sds or sds-fric", caller_, fix_->levels().factor(a));
          error->all(FLERR, msg);
        }
    }
    version_ = -1;  // rebuild (and check the time step) at the first contact of each run
    if (!fix_) build();
  }

  /* coefficients of a particle-particle contact */
  inline const mcg::ContactCoeffs &pair(int itype, int jtype, int i, int j) { return tab_[pair_key(itype, jtype, i, j)]; }
  /* coefficients of a contact of particle i with a wall of type wtype: own factor */
  inline const mcg::ContactCoeffs &wall(int itype, int wtype, int i) { return tab_[wall_key(itype, wtype, i)]; }
  /* the Hertz coefficients of a particle-particle contact, of a contact with a wall (hertz/cg) */
  inline const mcg::HertzCoeffs &hertz_pair(int itype, int jtype, int i, int j)
  {
    return htab_[pair_key(itype, jtype, i, j)];
  }
  inline const mcg::HertzCoeffs &hertz_wall(int itype, int wtype, int i) { return htab_[wall_key(itype, wtype, i)]; }
  /* the cohesion energy density of a contact, of a contact with a wall (sjkr/cg) */
  inline double cohesion_pair(int itype, int jtype, int i, int j) { return ctab_[pair_key(itype, jtype, i, j)]; }
  inline double cohesion_wall(int itype, int wtype, int i) { return ctab_[wall_key(itype, wtype, i)]; }

  ContactLaw law() const { return law_; }


  /* growth (fix mcg/factor): the work done on a contact of table key k (row + column) when a
     sphere grows r -> r_new against a partner of radius rj (0: a wall) at centre distance
     (wall: gap) dist, i.e. the change of the contact's elastic energy */
  inline double growth_work(int k, double r, double r_new, double rj, double dist) const
  {
    if (law_ == ContactLaw::Hertz) return mcg::hertz_growth_work(htab_[k].Estar, r, r_new, rj, dist);
    return mcg::growth_work(tab_[k].kn, r, r_new, rj, dist);
  }

  /* the duration of a contact of an entity (type, level a, mass m, regular radius r) with an
     equal one: pi sqrt(m_eff / kn) (linear), the Hertz contact's at the check velocity */
  double own_collision_time(int itype, int a, double m, double r)
  {
    if (law_ == ContactLaw::Hertz) {
      const double Es = hertz_levels(itype, itype, a, a).Estar;
      return Es > 0.0 ? mcg::hertz_collision_time(0.5 * m, 0.5 * r, Es, v_check_) : 0.0;
    }
    const double kn = kn_levels(itype, itype, a, a);
    return kn > 0.0 ? M_PI * std::sqrt(0.5 * m / kn) : 0.0;
  }

  /* the pair style's pass begins: fix mcg/factor's growth restores the radii after a build */
  inline void before_pair_forces()
  {
    if (fix_) fix_->before_pair_forces();
  }

  /* once per pass (pair style): build the table when a level appeared, contacts or not */
  inline void refresh()
  {
    if (fix_ && version_ != fix_->levels_version()) build();
  }

  mcg::Scaling scaling() const { return scaling_; }
  int version() const { return version_; }  // the levels' version the table was built for

  /* kn_current split for loops over one entity's contacts: kn_current(it, jt, a, b) is
     kn_at(row(it, a) + column(jt, b)), the row once per entity, the column once per atom
     (both valid until the table is built again: version()) */
  inline int row(int itype, int a) const { return ((fix_ ? a : 0) * nlev_ * nt1_ + itype) * nt1_; }
  inline int column(int jtype, int b) const { return (fix_ ? b : 0) * nt1_ * nt1_ + jtype; }
  inline double kn_at(int k) const { return tab_[k].kn; }

  /* normal stiffness of a contact of types (itype, jtype) between factor levels a and b */
  double kn_levels(int itype, int jtype, int a, int b)
  {
    if (fix_ && version_ != fix_->levels_version()) build();
    if (!fix_) a = b = 0;
    if (a >= nlev_ || b >= nlev_) return 0.0;
    return tab_[((a * nlev_ + b) * nt1_ + itype) * nt1_ + jtype].kn;
  }

  /* the Hertz coefficients of a contact of types (itype, jtype) between levels a and b */
  mcg::HertzCoeffs hertz_levels(int itype, int jtype, int a, int b)
  {
    if (fix_ && version_ != fix_->levels_version()) build();
    if (!fix_) a = b = 0;
    if (law_ != ContactLaw::Hertz || a >= nlev_ || b >= nlev_) return mcg::HertzCoeffs{0.0, 0.0, 0.0, 0.0};
    return htab_[((a * nlev_ + b) * nt1_ + itype) * nt1_ + jtype];
  }

  /* the same after refresh(), for levels a, b of entities present (no version check: for
     loops over many contacts) */
  inline double kn_current(int itype, int jtype, int a, int b) const
  {
    if (!fix_) a = b = 0;
    return tab_[((a * nlev_ + b) * nt1_ + itype) * nt1_ + jtype].kn;
  }

 private:
  /* the table index of a contact of particles i, j (types itype, jtype), of i with a wall of
     type wtype (its own factor); rebuilds the table first when a level appeared */
  inline int pair_key(int itype, int jtype, int i, int j)
  {
    if (!fix_) return itype * nt1_ + jtype;
    if (version_ != fix_->levels_version()) build();
    const int *const lev = fix_->level();
    return ((lev[i] * nlev_ + lev[j]) * nt1_ + itype) * nt1_ + jtype;
  }
  inline int wall_key(int itype, int wtype, int i)
  {
    if (!fix_) return itype * nt1_ + wtype;
    if (version_ != fix_->levels_version()) build();
    const int a = fix_->level()[i];
    return ((a * nlev_ + a) * nt1_ + itype) * nt1_ + wtype;
  }

  FixPropertyGlobal *property(PropertyRegistry &registry, const char *name, int nt)
  {
    return registry.getGlobalProperty(name, "property/global", "peratomtypepair", nt, nt, caller_);
  }
  FixPropertyGlobal *per_type(PropertyRegistry &registry, const char *name, int nt)
  {
    return registry.getGlobalProperty(name, "property/global", "peratomtype", nt, 0, caller_);
  }

  /* the primary contact of every type pair, as the law reads it */
  void read_primary(PropertyRegistry &registry, int nt)
  {
    if (law_ == ContactLaw::Cohesion) {
      FixPropertyGlobal *k = property(registry, "cohesionEnergyDensity", nt);
      cprimary_.assign(nt1_ * nt1_, 0.0);
      for (int i = 1; i <= nt; ++i)
        for (int j = 1; j <= nt; ++j) {
          const double v = k->compute_array(i - 1, j - 1);
          check(v >= 0.0, "cohesionEnergyDensity", i, j, v, "an energy density must be >= 0");
          cprimary_[i * nt1_ + j] = v / force->nktv2p;
        }
      return;
    }
    FixPropertyGlobal *kn = law_ == ContactLaw::Linear ? property(registry, "kn", nt) : NULL;
    FixPropertyGlobal *kt = law_ == ContactLaw::Linear ? property(registry, "kt", nt) : NULL;
    FixPropertyGlobal *Y = law_ == ContactLaw::Hertz ? per_type(registry, "youngsModulus", nt) : NULL;
    FixPropertyGlobal *nu = law_ == ContactLaw::Hertz ? per_type(registry, "poissonsRatio", nt) : NULL;
    FixPropertyGlobal *e = law_ != ContactLaw::Friction ? property(registry, "coefficientRestitution", nt) : NULL;
    FixPropertyGlobal *mu = property(registry, "coefficientFriction", nt);
    if (Y)
      for (int i = 1; i <= nt; ++i) {
        const double y = Y->compute_vector(i - 1), v = nu->compute_vector(i - 1);
        check(y > 0.0, "youngsModulus", i, 0, y, "a modulus must be > 0");
        check(v > -1.0 && v < 0.5, "poissonsRatio", i, 0, v, "it must lie in (-1, 0.5)");
      }
    primary_.assign(nt1_ * nt1_, mcg::ContactParams());
    hprimary_.assign(law_ == ContactLaw::Hertz ? nt1_ * nt1_ : 0, mcg::HertzPair());
    for (int i = 1; i <= nt; ++i)
      for (int j = 1; j <= nt; ++j) {
        mcg::ContactParams &p = primary_[i * nt1_ + j];
        if (kn) {
          p.kn = kn->compute_array(i - 1, j - 1) / force->nktv2p;
          p.kt = kt->compute_array(i - 1, j - 1) / force->nktv2p;
          check(p.kn >= 0.0, "kn", i, j, p.kn, "a stiffness must be >= 0");
          check(p.kt >= 0.0, "kt", i, j, p.kt, "a stiffness must be >= 0");
        }
        if (e) {
          p.e = e->compute_array(i - 1, j - 1);
          check(p.e > 0.0 && p.e <= 1.0, "coefficientRestitution", i, j, p.e, "it must lie in (0, 1]");
        }
        p.mu = mu->compute_array(i - 1, j - 1);
        check(p.mu >= 0.0, "coefficientFriction", i, j, p.mu, "it must be >= 0");
        if (Y) {  // LIGGGHTS' Yeff and Geff of the type pair, in force units
          const double Yi = Y->compute_vector(i - 1), Yj = Y->compute_vector(j - 1);
          const double vi = nu->compute_vector(i - 1), vj = nu->compute_vector(j - 1);
          mcg::HertzPair &h = hprimary_[i * nt1_ + j];
          h.Estar = mcg::effective_modulus(Yi, vi, Yj, vj) / force->nktv2p;
          h.Gstar = mcg::effective_shear_modulus(Yi, vi, Yj, vj) / force->nktv2p;
          h.e = p.e;
          h.mu = p.mu;
        }
      }
  }

  void check(bool ok, const char *name, int i, int j, double v, const char *why)
  {
    if (ok) return;
    char msg[300];
    if (j > 0)
      snprintf(msg, sizeof msg, "%s: property '%s' for types %d-%d is %g: %s", caller_, name, i, j, v, why);
    else
      snprintf(msg, sizeof msg, "%s: property '%s' for type %d is %g: %s", caller_, name, i, v, why);
    error->all(FLERR, msg);
  }

  void build()
  {
    std::vector<double> f(1, 1.0);
    if (fix_) {
      f = fix_->levels().factors();
      version_ = fix_->levels_version();
      if (f.empty()) f.push_back(1.0);  // no atoms yet
    }
    nlev_ = (int)f.size();
    tab_.resize((size_t)nlev_ * nlev_ * nt1_ * nt1_);
    htab_.resize(law_ == ContactLaw::Hertz ? tab_.size() : 0);
    ctab_.resize(law_ == ContactLaw::Cohesion ? tab_.size() : 0);
    for (int a = 0; a < nlev_; ++a)
      for (int b = 0; b < nlev_; ++b)
        for (int i = 1; i < nt1_; ++i)
          for (int j = 1; j < nt1_; ++j) {
            const size_t k = ((a * nlev_ + b) * nt1_ + i) * nt1_ + j;
            if (law_ == ContactLaw::Cohesion) {
              ctab_[k] = mcg::cohesion_density(cprimary_[i * nt1_ + j], f[a], f[b], scaling_);
              continue;
            }
            if (law_ == ContactLaw::Hertz) {  // the friction in both tables: history/cg reads tab_
              htab_[k] = mcg::hertz_coeffs(hprimary_[i * nt1_ + j], f[a], f[b], scaling_);
              tab_[k] = mcg::ContactCoeffs{0.0, 0.0, htab_[k].mu, 0.0, 0.0};
              continue;
            }
            // params mixing needs the regular masses of both levels (the lightest present)
            const double ma = fix_ && !is_wall_ ? fix_->min_mass(i, a) : 0.0;
            const double mb = fix_ && !is_wall_ ? fix_->min_mass(j, b) : 0.0;
            tab_[k] = mcg::mixed_coeffs(primary_[i * nt1_ + j], f[a], f[b], scaling_, mixing_, ma, mb);
          }
    if (fix_ && report_) check_timestep(f);
  }

  /* shortest undamped collision time pi sqrt(m_eff / kn) over every pair of levels and
     types present, of the lightest entities of each (a wall: the entity's own set, m_eff = m),
     and over the levels the MCG fixes announced (zone targets, adapt's ladder ends) that are not
     present yet, with the masses of a present level of the type scaled by (l / l_present)^3:
     a time step too long for a level a zone will make is found at the start of the run.
     Mixed pairs count: under l3 and SDS a 1 / 4 contact is 4 x shorter than a 1 / 1 one. */
  void check_timestep(const std::vector<double> &present)
  {
    std::vector<double> f(present);
    for (double l : fix_->announced_levels()) {
      bool known = false;
      for (double g : f) known = known || std::fabs(g - l) <= mcg::FACTOR_TOL * l;
      if (!known) f.push_back(l);
    }
    const int n = (int)f.size();
    auto mass = [&](int type, int a) -> double {
      if (a < nlev_) return fix_->min_mass(type, a);
      for (int k = 0; k < nlev_; ++k) {
        const double m = fix_->min_mass(type, k);
        if (m > 0.0) return m * std::pow(f[a] / f[k], 3);
      }
      return 0.0;
    };
    double tmin = 0.0, stab = 0.0;
    int amin = -1, bmin = -1, imin = 0, jmin = 0, sa = -1, sb = -1, si = 0, sj = 0;
    const double dt = update->dt;
    for (int a = 0; a < n; ++a)
      for (int b = is_wall_ ? a : 0; b < (is_wall_ ? a + 1 : n); ++b)
        for (int i = 1; i < nt1_; ++i)
          for (int j = 1; j < nt1_; ++j) {
            if (!is_wall_ && (b < a || (a == b && j < i))) continue;  // each unordered pair once
            const double mi = mass(i, a);
            const double mj = is_wall_ ? mi : mass(j, b);
            if (mi <= 0.0 || mj <= 0.0) continue;
            const double meff = is_wall_ ? mi : mi * mj / (mi + mj);
            if (law_ == ContactLaw::Hertz) {  // at the check velocity, the regular radii
              const mcg::HertzCoeffs h = mcg::hertz_coeffs(hprimary_[i * nt1_ + j], f[a], f[b], scaling_);
              if (h.Estar <= 0.0) continue;
              const double ri = 0.5 * f[a] * fix_->primary_diameter(i), rj = 0.5 * f[b] * fix_->primary_diameter(j);
              const double Rs = is_wall_ ? ri : mcg::effective_radius(ri, rj);
              const double tc = mcg::hertz_collision_time(meff, Rs, h.Estar, v_check_);
              if (amin < 0 || tc < tmin) { tmin = tc; amin = a; bmin = b; imin = i; jmin = j; }
              continue;  // the Hertz dashpot stiffens with the overlap: no fixed ratio to check
            }
            const mcg::ContactParams p = mcg::mixed_factor(primary_[i * nt1_ + j], f[a], f[b], scaling_);
            if (p.kn <= 0.0) continue;
            const double tc = mcg::undamped_collision_time(p.kn, meff);
            if (amin < 0 || tc < tmin) { tmin = tc; amin = a; bmin = b; imin = i; jmin = j; }
            // the coefficients as build() makes them (the table's, for levels present)
            const mcg::ContactCoeffs c = mcg::mixed_coeffs(primary_[i * nt1_ + j], f[a], f[b], scaling_, mixing_,
                                                           is_wall_ ? 0.0 : mi, is_wall_ ? 0.0 : mj);
            const double st = mcg::dashpot_stability(c.cn * std::sqrt(meff), meff, dt);
            if (sa < 0 || st > stab) { stab = st; sa = a; sb = b; si = i; sj = j; }
          }
    if (amin < 0) return;
    if (stab >= 2.0) {
      char pairname[200], msg[400];
      name_pair(pairname, sizeof pairname, f, sa, sb, si, sj);
      snprintf(msg, sizeof msg, "%s: the dashpot of the contact %s is unstable at dt %g: gamma dt / m_eff = %.3g >= 2; "
               "reduce the time step", caller_, pairname, dt, stab);
      error->all(FLERR, msg);
    }
    if (comm->me != 0) return;
    char pairname[200];
    name_pair(pairname, sizeof pairname, f, amin, bmin, imin, jmin);
    char msg[400];
    if (law_ == ContactLaw::Hertz)
      snprintf(msg, sizeof msg, "%s: scaling %s, shortest collision time %.4g s at %g m/s (%s), dt/t_c = %.3g",
               caller_, mcg::scaling_name(scaling_), tmin, v_check_, pairname, dt / tmin);
    else
      snprintf(msg, sizeof msg, "%s: scaling %s, shortest collision time %.4g s (%s), dt/t_c = %.3g", caller_,
               mcg::scaling_name(scaling_), tmin, pairname, dt / tmin);
    mcg_log_line(screen, logfile, msg);
    if (mixing_ == mcg::Mixing::Params && !is_wall_ && nlev_ > 1) {
      snprintf(msg, sizeof msg, "%s: mixed-factor damping by the mean of the same-factor dampings (mixing params)",
               caller_);
      mcg_log_line(screen, logfile, msg);
    }
    if (dt > dt_fraction_ * tmin) {
      char w[500];
      snprintf(w, sizeof w, "%s: time step %g exceeds %g of the shortest collision time %g (%s): "
               "the collision is resolved by fewer than %.0f steps", caller_, dt, dt_fraction_, tmin, pairname,
               1.0 / dt_fraction_);
      error->warning(FLERR, w);
    }
  }

  /* a level index at or past nlev_ is one announced by an MCG fix, not present yet */
  void name_pair(char *buf, size_t n, const std::vector<double> &f, int a, int b, int i, int j) const
  {
    const char *ea = a >= nlev_ ? " (to be made by a zone)" : "";
    const char *eb = b >= nlev_ ? " (to be made by a zone)" : "";
    if (is_wall_)
      snprintf(buf, n, "factor %.4g%s with a wall, types %d-%d", f[a], ea, i, j);
    else
      snprintf(buf, n, "factors %.4g%s / %.4g%s, types %d-%d", f[a], ea, f[b], eb, i, j);
  }

  bool is_wall_, report_;
  FixMcgFactor *fix_;
  int nt1_, nlev_, version_;
  mcg::Scaling scaling_;
  mcg::Mixing mixing_;
  ContactLaw law_;
  double dt_fraction_;
  double v_check_;  // the impact speed of the Hertz collision time checked [m/s]
  const char *caller_;
  std::vector<mcg::ContactParams> primary_;
  std::vector<mcg::HertzPair> hprimary_;  // Hertz: per type pair
  std::vector<mcg::ContactCoeffs> tab_;
  std::vector<mcg::HertzCoeffs> htab_;  // Hertz: per (factor pair, type pair), as tab_
  std::vector<double> cprimary_, ctab_;  // Cohesion: energy density per type pair; per (factor pair, type pair)
};

}  // namespace LIGGGHTS_MCG

#endif
