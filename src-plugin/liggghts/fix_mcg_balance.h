/* liggghts-mcg: dynamic load balance by shifting the processor cut planes.
   GPL-2.0-or-later, as LIGGGHTS.

   fix ID group mcg/balance every N thresh T [dims xyz] [weight entities|neighbors]
                                            [recount F] [bins B]

   MCG gathers its fine entities in the refinement zones, so the uniform processor grid of
   LIGGGHTS leaves some ranks with most of the work. Every N steps (and at the next
   re-neighbouring after the entity count changed by more than a fraction F) this fix
   measures the imbalance (max / mean of the ranks' cost); above T it moves the cut planes
   along the chosen axes (LIGGGHTS' non-uniform xsplit / ysplit / zsplit; the placement is
   physics/balance.h) and migrates the atoms to their new owners. It runs last in
   pre_exchange, after every fix that creates or deletes atoms, and it must be defined after
   them. Doc: src-plugin/doc/fix_mcg_balance.txt */
#ifdef FIX_CLASS

FixStyle(mcg/balance,FixMcgBalance)

#else

#ifndef LMP_FIX_MCG_BALANCE_H
#define LMP_FIX_MCG_BALANCE_H

#include "fix.h"
#include <vector>

namespace LAMMPS_NS {

class FixMcgBalance : public Fix {
 public:
  FixMcgBalance(class LAMMPS *, int, char **);
  int setmask();
  void init();
  void setup_pre_exchange();
  void post_integrate();
  void pre_exchange();
  double compute_vector(int);

 private:
  enum Weight { ENTITIES, NEIGHBORS };
  int every_;         // steps between checks
  double thresh_;     // rebalance above this imbalance
  double recount_;    // also check after the entity count changed by this fraction
  int dims_[3];       // axes whose cuts may move (and have more than one rank)
  int weight_;
  int bins_;          // histogram bins per rank along an axis
  bigint next_check_;
  bigint natoms_last_;  // entity count at the last check
  bool pending_;        // new cuts planned in post_integrate, applied in pre_exchange
  std::vector<double> cuts_[3];
  double imb_last_, imb_before_, imb_after_;
  int nbalance_;

  void local_weights(std::vector<double> &w, bool neighbors_valid);
  double measure(const std::vector<double> &w);
  void plan(const std::vector<double> &w);
  void apply();
  void check(bool neighbors_valid);
};

}  // namespace LAMMPS_NS

#endif
#endif
