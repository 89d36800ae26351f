// A head-on contact integrated directly, for the unit tests of the closed forms (independent of
// them): overlap x with m x'' = -F(x, x'), from x = 0, x' = v, RK4 with step h until x returns
// to 0 (the exit interpolated within the step). Returns the exit speed ratio, the contact
// duration and the largest overlap.
#ifndef MCG_TEST_INTEGRATE_CONTACT_H
#define MCG_TEST_INTEGRATE_CONTACT_H

#include <algorithm>

struct Measured {
  double e, tc, xmax;
};

/* accel(x, u): the acceleration -F(x, u) / m at overlap x and overlap rate u */
template <class Accel>
Measured integrate_contact(Accel accel, double v, double h)
{
  double x = 0.0, u = v, t = 0.0, xmax = 0.0;
  for (;;) {
    const double k1x = u, k1u = accel(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = accel(x + h * k3x, u + h * k3u);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (xn <= 0.0 && t > 0.0) {
      const double f = x / (x - xn);
      return {-(u + f * (un - u)) / v, t + f * h, xmax};
    }
    x = std::max(xn, 0.0);
    u = un;
    t += h;
    xmax = std::max(xmax, x);
  }
}

#endif
