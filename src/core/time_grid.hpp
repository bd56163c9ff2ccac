#pragma once
// Times on a grid of multiples of an interval, for output and checkpoint schedules.
#include <cmath>

namespace seiche::core {

// The first multiple k * interval after t; a t within 1e-9 interval below a multiple counts as
// on it (a participant that lands on a grid time may miss it by rounding).
inline double next_multiple(double t, double interval) {
  return (std::floor(t / interval + 1e-9) + 1.0) * interval;
}

}  // namespace seiche::core
