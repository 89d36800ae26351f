/* liggghts-mcg: do the contact models in use scale every entity's contacts?  GPL-2.0-or-later. */
#include "mcg_model_check.h"

#include <cstdio>
#include <cstring>

#include "error.h"
#include "fix.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "pair_gran.h"

namespace LIGGGHTS_MCG {

using namespace LAMMPS_NS;

namespace {
/* the sub-models whose scaling with the CG factor this package states: cohesion off or
   sjkr/cg (its energy density from the per-level table), rolling friction off, cdt or epsd2
   (cdt's torque mu_r R F_n and epsd2's spring k_t R^2 and limit mu_r R F_n follow the scaled
   normal model and the actual radius), the default surface; anything else would act on coarse
   grains unscaled */
template <class Model>
void check_sub_models(Error *error, Model *m, const char *who, double l)
{
  struct Allowed {
    const char *type, *what, *names[3];
  };
  const Allowed allowed[] = {{"cohesion", "cohesion model", {"off", "sjkr/cg", NULL}},
                             {"rolling_friction", "rolling-friction model", {"off", "cdt", "epsd2"}},
                             {"surface", "surface model", {"default", NULL, NULL}}};
  for (const Allowed &a : allowed) {
    bool ok = false;
    for (const char *n : a.names)
      if (n && m->contact_match(a.type, n)) ok = true;
    if (ok) continue;
    char msg[800];
    snprintf(msg, sizeof msg,
             "%.200s: entities with CG factor %g are present, but its %s has no stated scaling with the CG factor "
             "(supported: %s%s%s%s%s): it would act on coarse grains unscaled; remove it or use only entities of "
             "factor 1", who, l, a.what, a.names[0], a.names[1] ? ", " : "", a.names[1] ? a.names[1] : "",
             a.names[2] ? ", " : "", a.names[2] ? a.names[2] : "");
    error->all(FLERR, msg);
  }
}
}  // namespace

void check_contact_models(LAMMPS *lmp, const ModelLaws &laws, double l)
{
  Error *error = lmp->error;
  char msg[500];
  PairGran *pair = lmp->force->pair ? dynamic_cast<PairGran *>(lmp->force->pair_match("gran", 0)) : NULL;
  if (pair && l > 0.0 && !pair->contact_match("normal", "hooke/cg") && !pair->contact_match("normal", "hertz/cg")) {
    snprintf(msg, sizeof msg,
             "fix mcg/factor: entities with CG factor %g are present, but pair_style gran's normal model is not "
             "hooke/cg or hertz/cg: their contacts would be computed unscaled (use 'model hooke/cg tangential "
             "history/cg scaling l2|l3|sds|sds-fric', or 'model hertz/cg ...' for a Hertz material)", l);
    error->all(FLERR, msg);
  }
  if (pair && l > 0.0) check_sub_models(error, pair, "pair_style gran", l);
  Modify *modify = lmp->modify;
  for (int k = 0; k < modify->nfix; ++k) {
    Fix *f = modify->fix[k];
    if (strncmp(f->style, "wall/gran", 9) != 0) continue;
    FixWallGran *w = dynamic_cast<FixWallGran *>(f);
    if (!w) continue;
    if (!w->contact_match("normal", "hooke/cg") && !w->contact_match("normal", "hertz/cg")) {
      if (l > 0.0) {
        snprintf(msg, sizeof msg,
                 "fix %s (%s): entities with CG factor %g are present, but this wall's normal model is not "
                 "hooke/cg or hertz/cg: their wall contacts would be computed unscaled (use 'model hooke/cg ... "
                 "scaling' or 'model hertz/cg ... scaling' as the pair style does)", f->id, f->style, l);
        error->all(FLERR, msg);
      }
      continue;
    }
    if (l > 0.0) {
      snprintf(msg, sizeof msg, "fix %s (%s)", f->id, f->style);
      check_sub_models(error, w, msg, l);
    }
    const std::map<std::string, mcg::Scaling>::const_iterator it = laws.walls.find(f->id);
    if (laws.pair_registered && it != laws.walls.end() && it->second != laws.pair) {
      snprintf(msg, sizeof msg,
               "fix %s (%s): 'scaling %s' differs from the pair style's 'scaling %s': a grain must have one "
               "stiffness and damping law against grains and walls; give both the same law",
               f->id, f->style, mcg::scaling_name(it->second), mcg::scaling_name(laws.pair));
      error->all(FLERR, msg);
    }
  }
}

}  // namespace LIGGGHTS_MCG
