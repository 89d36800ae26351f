/* liggghts-mcg: the bridge between the CFD solver and LIGGGHTS in one process.
 * GPL-2.0-or-later. The only file of the CFD side that includes LIGGGHTS headers. */
#include "liggghts_bridge.h"

#include "atom.h"
#include "error.h"
#include "fix_mcg_cfd_force.h"
#include "fix_mcg_factor.h"
#include "fix_property_atom.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mcg {
namespace cfd {

using LAMMPS_NS::LAMMPS;

namespace {
LAMMPS_NS::FixMcgCfdForce *force_fix(LAMMPS *lmp)
{
  for (int k = 0; k < lmp->modify->nfix; ++k)
    if (std::string(lmp->modify->fix[k]->style) == "mcg/cfd/force")
      return static_cast<LAMMPS_NS::FixMcgCfdForce *>(lmp->modify->fix[k]);
  return 0;
}
}  // namespace

LiggghtsBridge::LiggghtsBridge(MPI_Comm comm, const std::string &script, const std::vector<std::string> &args)
    : lmp_(0), offset_(0), nlocal_(0), first_run_(true)
{
  MPI_Comm_dup(comm, &comm_);
  std::vector<std::string> a;
  a.push_back("liggghts");
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (size_t k = 0; k < a.size(); ++k) argv.push_back(const_cast<char *>(a[k].c_str()));
  lmp_ = new LAMMPS((int)argv.size(), argv.data(), comm_);
  lmp_->input->file(script.c_str());
  if (!force_fix(lmp_))
    lmp_->error->all(FLERR, "DEM-CFD coupling: the LIGGGHTS script must define 'fix ID all mcg/cfd/force'");
  if (!lmp_->atom->rmass_flag || !lmp_->atom->radius_flag || !lmp_->atom->density_flag)
    lmp_->error->all(FLERR, "DEM-CFD coupling: needs atom_style granular (radius, mass, density per atom)");
}

LiggghtsBridge::~LiggghtsBridge()
{
  delete lmp_;
  MPI_Comm_free(&comm_);
}

double LiggghtsBridge::timestep() const { return lmp_->update->dt; }

long LiggghtsBridge::natoms() const { return (long)lmp_->atom->natoms; }

void LiggghtsBridge::run(long n)
{
  char cmd[128];
  snprintf(cmd, sizeof cmd, "run %ld pre %s post no", n, first_run_ ? "yes" : "no");
  first_run_ = false;
  lmp_->input->one(cmd);
}

void LiggghtsBridge::gather(ParticleSet &all)
{
  LAMMPS_NS::Atom *atom = lmp_->atom;
  const int n = atom->nlocal;
  int nproc, me;
  MPI_Comm_size(comm_, &nproc);
  MPI_Comm_rank(comm_, &me);
  std::vector<int> counts(nproc), displs(nproc, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  for (int r = 1; r < nproc; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  const int total = displs[nproc - 1] + counts[nproc - 1];
  offset_ = displs[me];
  nlocal_ = n;

  const double *factor = 0;
  LAMMPS_NS::Fix *ff = lmp_->modify->find_fix_property("cgFactor", "property/atom", "scalar", 0, 0, "mcg coupling", false);
  if (ff) factor = ff->vector_atom;

  // the primary diameter per type from fix mcg/factor (its 'dp'); without it, from the volume
  LAMMPS_NS::FixMcgFactor *mf = static_cast<LAMMPS_NS::FixMcgFactor *>(lmp_->modify->find_fix_style("mcg/factor", 0));

  // one packed record per particle: tag, x(3), v(3), d, vol, l, dp
  const int w = 11;
  std::vector<double> mine((size_t)w * n), buf((size_t)w * total);
  for (int i = 0; i < n; ++i) {
    double *r = &mine[(size_t)w * i];
    r[0] = (double)atom->tag[i];
    for (int d = 0; d < 3; ++d) { r[1 + d] = atom->x[i][d]; r[4 + d] = atom->v[i][d]; }
    r[7] = 2.0 * atom->radius[i];
    r[8] = atom->rmass[i] / atom->density[i];
    r[9] = factor && factor[i] > 0.0 ? factor[i] : 1.0;
    r[10] = mf ? mf->primary_diameter(atom->type[i]) : std::cbrt(6.0 * r[8] / M_PI) / r[9];
  }
  std::vector<int> wc(nproc), wd(nproc);
  for (int r = 0; r < nproc; ++r) { wc[r] = w * counts[r]; wd[r] = w * displs[r]; }
  MPI_Allgatherv(mine.data(), w * n, MPI_DOUBLE, buf.data(), wc.data(), wd.data(), MPI_DOUBLE, comm_);

  all.tag.resize(total);
  all.x.resize(3 * (size_t)total);
  all.v.resize(3 * (size_t)total);
  all.d.resize(total);
  all.vol.resize(total);
  all.l.resize(total);
  all.dp.resize(total);
  for (int k = 0; k < total; ++k) {
    const double *r = &buf[(size_t)w * k];
    all.tag[k] = (long)r[0];
    for (int d = 0; d < 3; ++d) { all.x[3 * k + d] = r[1 + d]; all.v[3 * k + d] = r[4 + d]; }
    all.d[k] = r[7];
    all.vol[k] = r[8];
    all.l[k] = r[9];
    all.dp[k] = r[10];
  }
}

void LiggghtsBridge::set_forces(const std::vector<double> &f)
{
  LAMMPS_NS::FixMcgCfdForce *fix = force_fix(lmp_);
  if (lmp_->atom->nlocal != nlocal_)
    lmp_->error->one(FLERR, "DEM-CFD coupling: the atoms changed between gather and set_forces");
  double **a = fix->acceleration_array();
  const double *m = lmp_->atom->rmass;
  for (int i = 0; i < nlocal_; ++i)
    for (int d = 0; d < 3; ++d) a[i][d] = f[3 * (size_t)(offset_ + i) + d] / m[i];
}

}  // namespace cfd
}  // namespace mcg
