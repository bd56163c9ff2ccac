#pragma once
// A linear single-degree-of-freedom oscillator on moving ground, u'' + 2 zeta w u' + w^2 u =
// -a_g(t) (u relative to the ground), solved exactly for the piecewise-linear record (Nigam &
// Jennings 1969; Chopra, Dynamics of Structures, 4th ed. 2012, §5.2 and Table 5.2.1), and the
// response spectrum ordinates built on it: D = max |u|, V = w D, A = w^2 D (Chopra §6.6).
#include <vector>

#include "seismic/record.hpp"

namespace seiche::seismic {

// Relative displacement at the record's samples, from rest at t.front().
std::vector<double> sdof_displacement(const Record& r, double period, double damping);

struct SpectralOrdinate {
  double displacement = 0.0;         // D [m]
  double pseudo_velocity = 0.0;      // V = w D [m/s]
  double pseudo_acceleration = 0.0;  // A = w^2 D [m/s^2]
  double time = 0.0;                 // when |u| peaks [s]
};
SpectralOrdinate spectral_ordinate(const Record& r, double period, double damping);

}  // namespace seiche::seismic
