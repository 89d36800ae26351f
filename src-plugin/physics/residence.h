/* liggghts-mcg: residence-time records of entities that represent many primary particles.
   GPL-2.0-or-later.

   A grain of factor l stands for l^3 primary particles. Its record holds the first two moments
   of the residence times of the primaries it represents: mean = <tau>, m2 = <tau^2>.
   - Time in the zone adds dt to every primary of the grain: mean += dt, m2 += 2 mean dt + dt^2.
   - Refinement children represent a subset of their parent's primaries: they copy the record.
   - A merge of a (weight wa, share of the primaries) and b: the union's moments are the
     weighted means of the two records, wa a + (1 - wa) b, for both moments. This is the rule
     the MCG zones apply to every per-atom property (mass-weighted mean), so no zone needs to
     know about residence times.
   The distribution per primary particle is rebuilt from each record as two equal halves at
   mean -+ sd. After one merge of two equal grains (the pairwise bundling of the MCG zones)
   that is exact; after further merges the mean and the variance of the distribution stay
   exact, its shape within each grain is the two-point approximation. */
#ifndef MCG_PHYSICS_RESIDENCE_H
#define MCG_PHYSICS_RESIDENCE_H

#include <cmath>

namespace mcg {
namespace residence {

struct Record {
  double mean;  // <tau> over the represented primaries [s]
  double m2;    // <tau^2> [s^2]
};

/* dt spent in the zone by the whole grain */
inline void add(Record &r, double dt)
{
  r.m2 += 2.0 * r.mean * dt + dt * dt;
  r.mean += dt;
}

/* the record of the union of a (share wa of its primaries) and b (share 1 - wa) */
inline Record merge(const Record &a, const Record &b, double wa)
{
  return Record{wa * a.mean + (1.0 - wa) * b.mean, wa * a.m2 + (1.0 - wa) * b.m2};
}

inline double variance(const Record &r)
{
  const double v = r.m2 - r.mean * r.mean;
  return v > 0.0 ? v : 0.0;
}

/* the two residence times the record stands for, each for half of its primaries */
inline void two_point(const Record &r, double &lo, double &hi)
{
  const double s = std::sqrt(variance(r));
  lo = r.mean - s;
  hi = r.mean + s;
  if (lo < 0.0) {  // round-off only: times are >= 0
    hi += lo;
    lo = 0.0;
  }
}

}  // namespace residence
}  // namespace mcg

#endif
