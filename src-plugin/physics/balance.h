/* liggghts-mcg: processor cut planes that equalise a cost along one axis (fix mcg/balance).
 *
 * Pure C++. Along one axis of the box (coordinates as fractions 0..1), P ranks own the slabs
 * between P + 1 cuts (cut[0] = 0, cut[P] = 1). Given the cost of the atoms binned along the
 * axis (equal bins over 0..1), shift_cuts() puts cut i where the cumulative cost reaches i / P
 * of the total (linear inside a bin), as LAMMPS' `balance shift` does, with two limits:
 *  - a cut moves no farther than its neighbours' old positions (old[i-1] <= cut[i] <=
 *    old[i+1]), so a point of slab k lands in slab k-1, k or k+1: LIGGGHTS' mesh exchange and
 *    atom exchange, which talk to adjacent ranks only, stay correct;
 *  - slabs stay at least `minwidth` wide (the ghost cut-off, as a fraction).
 * Repeated calls converge where one call cannot reach the target.
 */
#ifndef MCG_BALANCE_H
#define MCG_BALANCE_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mcg {

/* max / mean of per-rank costs: 1 is perfect balance; 1 when there is no cost at all */
inline double imbalance(const std::vector<double> &cost)
{
  if (cost.empty()) return 1.0;
  double sum = 0.0, mx = 0.0;
  for (double c : cost) {
    sum += c;
    mx = std::max(mx, c);
  }
  if (sum <= 0.0) return 1.0;
  return mx * double(cost.size()) / sum;
}

/* cost of each slab [cut[k], cut[k+1]) from the binned cost (linear inside a bin) */
inline std::vector<double> slab_costs(const std::vector<double> &hist, const std::vector<double> &cut)
{
  const std::size_t nb = hist.size();
  std::vector<double> cum(nb + 1, 0.0);
  for (std::size_t b = 0; b < nb; ++b) cum[b + 1] = cum[b] + hist[b];
  auto at = [&](double f) {  // cumulative cost up to fraction f
    if (f <= 0.0) return 0.0;
    if (f >= 1.0) return cum[nb];
    const double u = f * double(nb);
    std::size_t b = std::min<std::size_t>(nb - 1, std::size_t(u));
    return cum[b] + (u - double(b)) * hist[b];
  };
  std::vector<double> c(cut.size() - 1);
  for (std::size_t k = 0; k + 1 < cut.size(); ++k) c[k] = at(cut[k + 1]) - at(cut[k]);
  return c;
}

/* the new cuts (see the file comment); old must hold P + 1 increasing cuts from 0 to 1 whose
   slabs are at least minwidth wide, and P * minwidth <= 1 */
inline std::vector<double> shift_cuts(const std::vector<double> &hist, const std::vector<double> &old, double minwidth)
{
  const std::size_t P = old.size() - 1, nb = hist.size();
  std::vector<double> cut(old);
  double total = 0.0;
  for (double h : hist) total += h;
  if (P < 2 || nb == 0 || total <= 0.0) return cut;
  // target positions: cumulative cost = i / P of the total
  std::size_t b = 0;
  double cum = 0.0;
  for (std::size_t i = 1; i < P; ++i) {
    const double want = total * double(i) / double(P);
    while (b < nb && cum + hist[b] < want) cum += hist[b++];
    double f;
    if (b >= nb) f = 1.0;
    else if (hist[b] > 0.0) f = (double(b) + (want - cum) / hist[b]) / double(nb);
    else f = double(b) / double(nb);
    cut[i] = std::min(std::max(f, old[i - 1]), old[i + 1]);
  }
  // slabs at least minwidth wide (the old cuts satisfy it, so the window above still holds)
  for (std::size_t i = 1; i < P; ++i) cut[i] = std::max(cut[i], cut[i - 1] + minwidth);
  for (std::size_t i = P - 1; i >= 1; --i) cut[i] = std::min(cut[i], cut[i + 1] - minwidth);
  cut[0] = 0.0;
  cut[P] = 1.0;
  return cut;
}

}  // namespace mcg

#endif
