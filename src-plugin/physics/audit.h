/* liggghts-mcg: what a level change does to mass, momentum, angular momentum and kinetic
 * energy.
 *
 * Pure C++. One event (a refinement: a parent replaced by its children; a coarsening: two
 * partners replaced by their grain) is the entities it removes and the entities it creates,
 * each a solid sphere (I = 2/5 m r^2) with mass, position, velocity, spin and contact radius.
 * The changes are taken about the event's centre of mass `c` (the parent's place; the
 * partners' mass-weighted centre): angular momentum = spin (I omega) + orbital
 * (m (x - c) x v). The change of the first moment of mass, sum m x, is kept too: a merged
 * grain placed at one partner's place moves the centre of mass (and so the potential energy
 * in gravity, g . sum m x). An Audit sums the events' changes, kept apart by kind.
 */
#ifndef MCG_AUDIT_H
#define MCG_AUDIT_H

namespace mcg {

struct Change {
  double mass = 0.0;
  double momentum[3] = {0.0, 0.0, 0.0};
  double spin[3] = {0.0, 0.0, 0.0};     // change of sum I omega
  double orbital[3] = {0.0, 0.0, 0.0};  // change of sum m (x - c) x v
  double ke_trans = 0.0;                // change of sum m v^2 / 2
  double ke_rot = 0.0;                  // change of sum I omega^2 / 2
  double moment[3] = {0.0, 0.0, 0.0};   // change of sum m x
  long events = 0;

  double angular(int d) const { return spin[d] + orbital[d]; }

  /* one entity of the event: sign +1 created, -1 removed; c the event's centre of mass */
  void add(double sign, double m, const double x[3], const double v[3], const double w[3], double r,
           const double c[3])
  {
    const double I = 0.4 * m * r * r;
    const double rel[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
    const double rxv[3] = {rel[1] * v[2] - rel[2] * v[1], rel[2] * v[0] - rel[0] * v[2], rel[0] * v[1] - rel[1] * v[0]};
    mass += sign * m;
    for (int d = 0; d < 3; ++d) {
      momentum[d] += sign * m * v[d];
      spin[d] += sign * I * w[d];
      orbital[d] += sign * m * rxv[d];
      moment[d] += sign * m * rel[d];  // sum m (x - c): the same change as sum m x, mass kept
    }
    ke_trans += sign * 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    ke_rot += sign * 0.5 * I * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  }

  void accumulate(const Change &o)
  {
    mass += o.mass;
    for (int d = 0; d < 3; ++d) {
      momentum[d] += o.momentum[d];
      spin[d] += o.spin[d];
      orbital[d] += o.orbital[d];
      moment[d] += o.moment[d];
    }
    ke_trans += o.ke_trans;
    ke_rot += o.ke_rot;
    events += o.events;
  }

  /* flat form for a reduction over ranks (COUNT numbers) */
  static const int COUNT = 16;
  void pack(double *b) const
  {
    b[0] = mass;
    for (int d = 0; d < 3; ++d) {
      b[1 + d] = momentum[d];
      b[4 + d] = spin[d];
      b[7 + d] = orbital[d];
    }
    b[10] = ke_trans;
    b[11] = ke_rot;
    b[12] = (double)events;
    for (int d = 0; d < 3; ++d) b[13 + d] = moment[d];
  }
  void unpack(const double *b)
  {
    mass = b[0];
    for (int d = 0; d < 3; ++d) {
      momentum[d] = b[1 + d];
      spin[d] = b[4 + d];
      orbital[d] = b[7 + d];
    }
    ke_trans = b[10];
    ke_rot = b[11];
    events = (long)(b[12] + 0.5);
    for (int d = 0; d < 3; ++d) moment[d] = b[13 + d];
  }
};

}  // namespace mcg

#endif
