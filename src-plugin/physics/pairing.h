/* liggghts-mcg: nearest-available-neighbour pairing for coarsening (Brandt et al. 3.3.1).
 *
 * Pure C++. Candidates carry a position, a key (only equal keys pair: same factor level and
 * type), a search radius and an id that fixes the processing order (the atom tag, so the
 * result does not depend on the storage order). In id order, each unpaired candidate pairs
 * with its nearest unpaired candidate of the same key within the search radius; a candidate
 * already taken is skipped ("nearest available neighbour"), so each joins at most one pair.
 * The search runs over a cell grid of the largest search radius: O(n) for n candidates.
 * Along the periodic axes of a PairBox, distances are those of the nearest periodic image.
 */
#ifndef MCG_PAIRING_H
#define MCG_PAIRING_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mcg {

struct Candidate {
  double x[3];
  long long key;  // equal keys pair: see pairing_key()
  double search;  // largest centre distance of a partner
  long id;
};

/* the key of an entity of factor l and atom type: equal for the same factor (to the 6 digits
   the factors carry) and type, different otherwise, whether or not the factor is a level
   already known to the run (a zone earlier in the same step may have just made it) */
inline long long pairing_key(double l, int type, int ntypes)
{
  return std::llround(l * 1e6) * (long long)(ntypes + 1) + type;
}

/* Where the grain bundled from a pair is placed: at one partner's place, with its radius (the
   paper's rule; the grain inherits that partner's overlaps and no other). Which partner must
   not follow the processing order: the lower tag is, in a stream, mostly the entity made
   earlier and so the one further downstream (in the Wurster tube 84 % of the bundled pairs
   above l = 1 had the lower tag above), and placing every grain there moves the other
   partner's mass downstream by the pair's distance, a transport no force made, which a
   counting plane in the stream sees as mass that crossed it uncounted. The partner is drawn
   by a hash of the two tags instead: each with probability 1/2, independent of the order,
   the positions and the decomposition, the same on every rank. */
enum class Placement { Random, LowerTag };

inline bool place_at_second(long ida, long idb)
{
  unsigned long long z = ((unsigned long long)std::min(ida, idb) << 32) ^ (unsigned long long)std::max(ida, idb);
  z += 0x9e3779b97f4a7c15ULL;  // splitmix64
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const bool low_bit = (z & 1ULL) != 0;
  // the answer refers to the second argument: swapping the arguments swaps it
  return ida < idb ? low_bit : !low_bit;
}

/* the box, for periodic images: along a periodic axis, distances are minimum-image ones */
struct PairBox {
  bool periodic[3] = {false, false, false};
  double lo[3] = {0.0, 0.0, 0.0};
  double len[3] = {0.0, 0.0, 0.0};
};

inline std::vector<std::pair<int, int>> pair_nearest(const std::vector<Candidate> &c, const PairBox &box = PairBox())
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
  // cells at least the largest search radius wide; along a periodic axis a whole number of
  // them spans the period, and cell indices wrap
  long ncell[3] = {0, 0, 0};
  double width[3] = {cell, cell, cell};
  for (int d = 0; d < 3; ++d)
    if (box.periodic[d]) {
      ncell[d] = std::max(1L, (long)std::floor(box.len[d] / cell));
      width[d] = box.len[d] / ncell[d];
      lo[d] = box.lo[d];
    }
  auto wrap = [&](long i, int d) { return ncell[d] ? ((i % ncell[d]) + ncell[d]) % ncell[d] : i; };
  auto cell_of = [&](const double *x, int d) { return wrap((long)std::floor((x[d] - lo[d]) / width[d]), d); };
  auto hash = [](long i, long j, long k) {
    return (std::uint64_t)(i * 73856093L) ^ (std::uint64_t)(j * 19349663L) ^ (std::uint64_t)(k * 83492791L);
  };
  std::vector<std::array<long, 3>> cells(n);
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  grid.reserve(2 * n);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) cells[i][d] = cell_of(c[i].x, d);
    grid[hash(cells[i][0], cells[i][1], cells[i][2])].push_back(i);
  }
  auto delta = [&](const Candidate &p, const Candidate &q, int d) {
    double v = q.x[d] - p.x[d];
    if (box.periodic[d]) v -= box.len[d] * std::round(v / box.len[d]);
    return v;
  };

  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return c[a].id < c[b].id; });
  std::vector<char> taken(n, 0);
  std::vector<std::array<long, 3>> visit;

  for (int i : order) {
    if (taken[i]) continue;
    // the (up to 27) distinct neighbour cells: with fewer than 3 cells along a periodic
    // axis, wrapped indices repeat
    visit.clear();
    for (long a = -1; a <= 1; ++a)
      for (long b = -1; b <= 1; ++b)
        for (long d = -1; d <= 1; ++d) {
          const std::array<long, 3> q = {wrap(cells[i][0] + a, 0), wrap(cells[i][1] + b, 1), wrap(cells[i][2] + d, 2)};
          if (std::find(visit.begin(), visit.end(), q) == visit.end()) visit.push_back(q);
        }
    int best = -1;
    double bestd = 0.0;
    for (const std::array<long, 3> &q : visit) {
      auto it = grid.find(hash(q[0], q[1], q[2]));
      if (it == grid.end()) continue;
      for (int j : it->second) {
        if (j == i || taken[j] || c[j].key != c[i].key) continue;
        if (cells[j] != q) continue;  // hash collision
        const double dx = delta(c[i], c[j], 0), dy = delta(c[i], c[j], 1), dz = delta(c[i], c[j], 2);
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
