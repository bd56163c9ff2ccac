#pragma once
// Linear sine sweep of constant acceleration amplitude A from f_start to f_end over `duration`
// T (a swept-sine test, e.g. ISO 16063 / shaking-table practice): the phase and the
// instantaneous angular frequency
//   phi(t) = 2 pi (f0 t + (f1 - f0) t^2 / (2 T)),  w(t) = phi'(t) = 2 pi (f0 + (f1 - f0) t / T),
// and the displacement D(t) = -A sin(phi) / w^2, whose second derivative is
//   D'' = -A [s'' sin(phi) + 2 s' w cos(phi) + s (phi'' cos(phi) - w^2 sin(phi))],  s = 1 / w^2,
// that is A sin(phi) up to terms of relative size phi'' / w^2 (small for a slow sweep).
// After T the frequency stays f_end (the envelope normally ends the motion at T).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "seismic/envelope.hpp"

namespace seiche::seismic {

struct SineSweep {
  double amplitude = 0.0;  // A [m/s^2]
  double f_start = 0.0;    // f0 [Hz] (> 0)
  double f_end = 0.0;      // f1 [Hz] (> 0)
  double duration = 0.0;   // T [s]

  Scalar3 at(double t) const {
    const double two_pi = 2.0 * std::numbers::pi;
    const double tt = std::min(t, duration);
    const double rate = (f_end - f_start) / duration;  // df/dt [Hz/s]
    double phi = two_pi * (f_start * tt + 0.5 * rate * tt * tt);
    double w = two_pi * (f_start + rate * tt), dw = t < duration ? two_pi * rate : 0.0;
    if (t > duration) phi += two_pi * f_end * (t - duration);
    const double s = 1.0 / (w * w), ds = -2.0 * dw / (w * w * w),
                 dds = 6.0 * dw * dw / (w * w * w * w);
    const double sn = std::sin(phi), cs = std::cos(phi);
    return {-amplitude * s * sn, -amplitude * (ds * sn + s * w * cs),
            -amplitude * (dds * sn + 2.0 * ds * w * cs + s * (dw * cs - w * w * sn))};
  }
};

}  // namespace seiche::seismic
