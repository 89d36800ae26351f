/* liggghts-mcg: the particle side of the in-process DEM-CFD coupling.  GPL-2.0-or-later. */
#include "fix_mcg_cfd_force.h"

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "update.h"
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

FixMcgCfdForce::FixMcgCfdForce(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), fix_force_(0)
{
  if (narg != 3) error->fix_error(FLERR, this, "takes no arguments: fix ID all mcg/cfd/force");
  if (igroup != 0) error->fix_error(FLERR, this, "the group must be 'all'");
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  total_[0] = total_[1] = total_[2] = 0.0;
  total_step_ = -1;
}

void FixMcgCfdForce::post_create()
{
  fix_force_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("mcgCfdAcc", "property/atom", "vector", 3, 0, style, false));
  if (!fix_force_) {
    const char *fixarg[11] = {"mcgCfdAcc", "all", "property/atom", "mcgCfdAcc", "vector",
                              "yes" /*restart*/, "no" /*ghost*/, "no" /*reverse*/, "0.", "0.", "0."};
    fix_force_ = modify->add_fix_property_atom(11, const_cast<char **>(fixarg), style);
  }
}

int FixMcgCfdForce::setmask() { return POST_FORCE; }

void FixMcgCfdForce::init()
{
  fix_force_ = static_cast<FixPropertyAtom *>(
      modify->find_fix_property("mcgCfdAcc", "property/atom", "vector", 3, 0, style));
}

void FixMcgCfdForce::setup(int) { post_force(0); }

double **FixMcgCfdForce::acceleration_array() { return fix_force_->array_atom; }

void FixMcgCfdForce::post_force(int)
{
  // the property holds the force per unit mass: MCG children and merged grains inherit it
  // (copied, mass-weighted on merges) and keep the force proportional to their mass
  total_step_ = -1;  // the coupling may have written new values since the last sum
  double **f = atom->f;
  double **a = fix_force_->array_atom;
  const double *m = atom->rmass;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int d = 0; d < 3; ++d) f[i][d] += m[i] * a[i][d];
}

/* the total is summed only when output asks for it (one collective per step at most) */
double FixMcgCfdForce::compute_vector(int n)
{
  if (total_step_ != update->ntimestep) {
    total_step_ = update->ntimestep;
    double **a = fix_force_->array_atom;
    const double *m = atom->rmass;
    double loc[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < atom->nlocal; ++i)
      for (int d = 0; d < 3; ++d) loc[d] += m[i] * a[i][d];
    MPI_Allreduce(loc, total_, 3, MPI_DOUBLE, MPI_SUM, world);
  }
  return total_[n];
}
