#pragma once
// Harmonic ground motion of acceleration amplitude A and frequency f: the displacement
//   D(t) = -(A / w^2) sin(w t),  w = 2 pi f,  so that  D''(t) = A sin(w t),
// defined by its displacement so that the ground oscillates about its start (no drift), the
// acceleration a(t) = A sin(w t) once the envelope (envelope.hpp) is 1.
#include <cmath>
#include <numbers>

#include "seismic/envelope.hpp"

namespace seiche::seismic {

struct Harmonic {
  double amplitude = 0.0;  // A [m/s^2]
  double frequency = 0.0;  // f [Hz]

  Scalar3 at(double t) const {
    const double w = 2.0 * std::numbers::pi * frequency;
    const double s = std::sin(w * t), c = std::cos(w * t);
    return {-amplitude / (w * w) * s, -amplitude / w * c, amplitude * s};
  }
};

}  // namespace seiche::seismic
