#pragma once
// Tait EOS (Batchelor 1967; Monaghan 1994, eq. 3.4; docs/architecture.md "Reference model"):
//   P = B [(rho/rho0)^gamma - 1],  B = c0^2 rho0 / gamma
// and its inverse for hydrostatic initial states, and the local sound speed
//   c = c0 (rho/rho0)^((gamma-1)/2).
// Cavitation: the gauge pressure is floored at the vapour pressure when one is given.
#include <cmath>

namespace seiche::sph {

struct TaitEos {
  double rho0 = 1000.0;
  double c0 = 10.0;
  double gamma = 7.0;
  double p_floor = -INFINITY;  // vapour pressure (gauge); -inf: no cavitation floor

  double b() const { return c0 * c0 * rho0 / gamma; }

  // P(rho), Tait with the cavitation floor.
  double pressure(double rho) const {
    const double ratio = rho / rho0;
    // gamma = 7 is the common case: three multiplications instead of pow.
    const double r3 = ratio * ratio * ratio;
    const double r7 = gamma == 7.0 ? r3 * r3 * ratio : std::pow(ratio, gamma);
    return std::max(b() * (r7 - 1.0), p_floor);
  }

  // rho(P), the inverse Tait equation.
  double density(double p) const { return rho0 * std::pow(1.0 + p / b(), 1.0 / gamma); }

  // c(rho); gamma = 7 (exponent 3) without pow, as it is evaluated per neighbour pair.
  double sound_speed(double rho) const {
    const double ratio = rho / rho0;
    return gamma == 7.0 ? c0 * ratio * ratio * ratio : c0 * std::pow(ratio, 0.5 * (gamma - 1.0));
  }
};

}  // namespace seiche::sph
