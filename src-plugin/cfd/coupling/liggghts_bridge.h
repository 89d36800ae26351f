/* liggghts-mcg: the bridge between the CFD solver and LIGGGHTS in one process.
 * GPL-2.0-or-later.
 *
 * The only interface of the CFD side to LIGGGHTS: this header includes neither LIGGGHTS nor
 * OpenFOAM, and liggghts_bridge.cpp is the only file that includes LIGGGHTS headers. The
 * LIGGGHTS instance runs on the same ranks as the solver (a duplicated communicator). The
 * input script must define 'fix ID all mcg/cfd/force'; the CG factor comes from
 * 'fix mcg/factor' when there is one (else every particle is a primary particle).
 */
#ifndef MCG_CFD_LIGGGHTS_BRIDGE_H
#define MCG_CFD_LIGGGHTS_BRIDGE_H

#include <mpi.h>
#include <string>
#include <vector>

namespace LAMMPS_NS { class LAMMPS; }

namespace mcg {
namespace cfd {

/* every particle of the run, on every rank (gathered rank by rank) */
struct ParticleSet {
  std::vector<long> tag;
  std::vector<double> x;       // position, 3 per particle
  std::vector<double> v;       // velocity, 3 per particle
  std::vector<double> d;       // actual (possibly shrunk) diameter
  std::vector<double> vol;     // regular volume: mass / density (l^3 primary volumes)
  std::vector<double> l;       // CG factor
  std::vector<double> dp;      // primary-particle diameter (regular diameter / l)
  size_t size() const { return tag.size(); }
};

class LiggghtsBridge {
 public:
  /* starts LIGGGHTS on comm with the given command-line arguments (e.g. -log, -var) and
     runs the input script */
  LiggghtsBridge(MPI_Comm comm, const std::string &script, const std::vector<std::string> &args);
  ~LiggghtsBridge();

  double timestep() const;
  long natoms() const;
  /* advance the DEM by n steps */
  void run(long n);
  /* every particle on every rank */
  void gather(ParticleSet &all);
  /* the fluid force per particle (3 per particle, in the order of the last gather, the same
     on every rank): each rank takes its own atoms' share */
  void set_forces(const std::vector<double> &f);

 private:
  LAMMPS_NS::LAMMPS *lmp_;
  MPI_Comm comm_;
  int offset_;   // this rank's first particle in the gathered set
  int nlocal_;   // this rank's particles at the last gather
  bool first_run_;
};

}  // namespace cfd
}  // namespace mcg

#endif
