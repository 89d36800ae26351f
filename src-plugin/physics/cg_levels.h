/* liggghts-mcg: the set of CG factor levels present in a run.
 *
 * Pure C++. Factors closer than a relative tolerance are one level; the set only grows,
 * in ascending order of insertion batches so that every MPI rank that inserts the same
 * factors in the same order ends with the same indices.
 */
#ifndef MCG_CG_LEVELS_H
#define MCG_CG_LEVELS_H

#include <algorithm>
#include <cmath>
#include <vector>

#include "tolerances.h"

namespace mcg {

class LevelSet {
 public:
  explicit LevelSet(double rel_tol = FACTOR_TOL) : tol_(rel_tol) {}

  int size() const { return (int)f_.size(); }
  double factor(int i) const { return f_[i]; }
  const std::vector<double> &factors() const { return f_; }

  /* index of the level that matches l, or -1 */
  int find(double l) const
  {
    for (int i = 0; i < (int)f_.size(); ++i)
      if (std::fabs(f_[i] - l) <= tol_ * f_[i]) return i;
    return -1;
  }

  /* add l if new; returns its index */
  int insert(double l)
  {
    const int i = find(l);
    if (i >= 0) return i;
    f_.push_back(l);
    return (int)f_.size() - 1;
  }

  /* add a batch (e.g. gathered from all ranks) in a rank-independent order; returns the
     number of new levels */
  int insert_batch(std::vector<double> batch)
  {
    std::sort(batch.begin(), batch.end());
    const int before = size();
    for (double l : batch) insert(l);
    return size() - before;
  }

  /* primary particles represented by one entity of level i: l^3, an integer for every
     factor reached by halving or pairwise bundling from an integer-cubed factor */
  double represented(int i) const { return represented_by(f_[i]); }

  static double represented_by(double l)
  {
    const double n = l * l * l;
    const double r = std::round(n);
    return std::fabs(n - r) <= COUNT_SNAP_TOL * n ? r : n;
  }

 private:
  double tol_;
  std::vector<double> f_;
};

}  // namespace mcg

#endif
