/* liggghts-mcg: nearest-available-neighbour pairing for coarsening (Brandt et al. 3.3.1).
 *
 * Pure C++. Candidates carry a position, a key (only equal keys pair: same factor level and
 * type), a search radius and an id that fixes the processing order (the atom tag, so the
 * result does not depend on the storage order). In id order, each unpaired candidate pairs
 * with its nearest unpaired candidate of the same key within the search radius; a candidate
 * already taken is skipped ("nearest available neighbour"), so each joins at most one pair.
 * The search runs over a cell grid of the largest search radius: O(n) for n candidates.
 */
#ifndef MCG_PAIRING_H
#define MCG_PAIRING_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mcg {

struct Candidate {
  double x[3];
  int key;
  double search;  // largest centre distance of a partner
  long id;
};

inline std::vector<std::pair<int, int>> pair_nearest(const std::vector<Candidate> &c)
{
  std::vector<std::pair<int, int>> pairs;
  const int n = (int)c.size();
  if (n < 2) return pairs;
  double cell = 0.0;
  double lo[3] = {c[0].x[0], c[0].x[1], c[0].x[2]};
  for (const Candidate &q : c) {
    cell = std::max(cell, q.search);
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], q.x[d]);
  }
  if (!(cell > 0.0)) return pairs;
  auto cell_of = [&](const double *x, int d) { return (long)std::floor((x[d] - lo[d]) / cell); };
  auto hash = [](long i, long j, long k) {
    return (std::uint64_t)(i * 73856093L) ^ (std::uint64_t)(j * 19349663L) ^ (std::uint64_t)(k * 83492791L);
  };
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  grid.reserve(2 * n);
  for (int i = 0; i < n; ++i) grid[hash(cell_of(c[i].x, 0), cell_of(c[i].x, 1), cell_of(c[i].x, 2))].push_back(i);

  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return c[a].id < c[b].id; });
  std::vector<char> taken(n, 0);

  for (int i : order) {
    if (taken[i]) continue;
    const long ci = cell_of(c[i].x, 0), cj = cell_of(c[i].x, 1), ck = cell_of(c[i].x, 2);
    int best = -1;
    double bestd = 0.0;
    for (long a = ci - 1; a <= ci + 1; ++a)
      for (long b = cj - 1; b <= cj + 1; ++b)
        for (long d = ck - 1; d <= ck + 1; ++d) {
          auto it = grid.find(hash(a, b, d));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j == i || taken[j] || c[j].key != c[i].key) continue;
            if (cell_of(c[j].x, 0) != a || cell_of(c[j].x, 1) != b || cell_of(c[j].x, 2) != d) continue;  // hash collision
            const double dx = c[j].x[0] - c[i].x[0], dy = c[j].x[1] - c[i].x[1], dz = c[j].x[2] - c[i].x[2];
            const double dist2 = dx * dx + dy * dy + dz * dz;
            const double s = std::min(c[i].search, c[j].search);
            if (dist2 > s * s) continue;
            if (best < 0 || dist2 < bestd || (dist2 == bestd && c[j].id < c[best].id)) {
              best = j;
              bestd = dist2;
            }
          }
        }
    if (best >= 0) {
      taken[i] = taken[best] = 1;
      pairs.push_back(std::make_pair(i, best));
    }
  }
  return pairs;
}

}  // namespace mcg

#endif
