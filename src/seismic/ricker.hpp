#pragma once
// Ricker wavelet ground acceleration of peak A, peak frequency f_p and peak time t0 (Ricker
// 1943; the "Mexican hat", the second derivative of a Gaussian):
//   a(t) = A (1 - 2 u^2) exp(-u^2),  u = pi f_p (t - t0),
// from the displacement D(t) = -A / (2 pi^2 f_p^2) exp(-u^2), so that D'' = a exactly and the
// ground returns to its start (zero net velocity and displacement).
#include <cmath>
#include <numbers>

#include "seismic/envelope.hpp"

namespace seiche::seismic {

struct Ricker {
  double amplitude = 0.0;  // A [m/s^2]
  double frequency = 0.0;  // f_p [Hz]
  double peak_time = 0.0;  // t0 [s]

  Scalar3 at(double t) const {
    const double pf = std::numbers::pi * frequency, u = pf * (t - peak_time);
    const double e = std::exp(-u * u);
    return {-amplitude / (2.0 * pf * pf) * e, amplitude * u / pf * e,
            amplitude * (1.0 - 2.0 * u * u) * e};
  }
};

}  // namespace seiche::seismic
