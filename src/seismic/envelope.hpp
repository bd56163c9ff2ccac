#pragma once
// The smooth envelope r(t) of an analytic ground motion d(t) = r(t) D(t) (ground_motion.hpp): a
// cosine ramp from 0 to 1 over [0, ramp], and, for a motion of finite `duration`, the mirror
// ramp from 1 to 0 over [duration - ramp, duration] (0 after):
//   r_up(t) = (1 - cos(pi t / T_r)) / 2,  r_down(t) = (1 + cos(pi (t - t_d + T_r) / T_r)) / 2.
// r, r' and r'' are continuous except r'' at the ends of the ramps (a jump of pi^2 / (2 T_r^2)),
// so the ground starts (and stops) at rest: d = v = 0 and a = r D'' + 2 r' D' + r'' D = 0 at t = 0.
#include <cmath>
#include <limits>
#include <numbers>

namespace seiche::seismic {

// A scalar motion and its first two time derivatives.
struct Scalar3 {
  double f = 0.0, df = 0.0, ddf = 0.0;
};

struct Envelope {
  double ramp = 0.0;                                          // T_r [s] (0: no ramp)
  double duration = std::numeric_limits<double>::infinity();  // t_d [s]

  Scalar3 at(double t) const {
    if (t <= 0.0 || t >= duration) return {};
    const Scalar3 up = half_cosine(t, +1.0), down = half_cosine(duration - t, -1.0);
    // Product rule: (u w)' = u' w + u w', (u w)'' = u'' w + 2 u' w' + u w''.
    return {up.f * down.f, up.df * down.f + up.f * down.df,
            up.ddf * down.f + 2.0 * up.df * down.df + up.f * down.ddf};
  }

 private:
  // (1 - cos(pi s / T_r)) / 2 for s < T_r, else 1; `sign` = -1 when s = t_d - t (ds/dt = -1).
  Scalar3 half_cosine(double s, double sign) const {
    if (!(ramp > 0.0) || s >= ramp) return {1.0, 0.0, 0.0};
    const double w = std::numbers::pi / ramp;
    return {0.5 * (1.0 - std::cos(w * s)), sign * 0.5 * w * std::sin(w * s),
            0.5 * w * w * std::cos(w * s)};
  }
};

}  // namespace seiche::seismic
