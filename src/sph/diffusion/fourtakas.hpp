#pragma once
// Density diffusion of Fourtakas et al. 2019 (Comput. Fluids 190, eq. 22; DualSPHysics DDT2):
// the Molteni-Colagrossi term acting on the dynamic part of the density only,
//   drho_a/dt += 2 delta h c0 sum_b [(rho_b - rho_a) - rho^H_ba] (-f) V_b
//   rho^H_ba = rho0 [(1 + rho0 g . r_ba / B)^(1/gamma) - 1]       (hydrostatic density difference)
// so that a fluid at rest in a hydrostatic state feels no diffusion. Fluid pairs only.
#include <cmath>

#include "core/types.hpp"

namespace seiche::sph {

struct FourtakasDiffusion {
  double coef = 0.0;  // 2 delta h c0
  double rho0 = 1000.0;
  double b = 1.0;  // Tait B
  double inv_gamma = 1.0 / 7.0;
  Vec3 g{0.0, 0.0, -9.81};

  // rho^H_ba for the separation r_ba = r_b - r_a. Between neighbours x = P^H_ba / B is small
  // (|x| <= 2 gamma g h / c0^2, about 0.02 for c0 = 10 sqrt(g H)): there the binomial series to
  // x^4 replaces pow (measured: pow was 44% of a force pass), with a relative error below
  // 1e-6 for |x| < 0.05 (next term C(1/7, 5) x^5 ~ 0.025 x^5).
  double hydrostatic(double rbax, double rbay, double rbaz) const {
    const double x = rho0 * (g.x() * rbax + g.y() * rbay + g.z() * rbaz) / b;
    if (std::abs(x) < 0.05) return series(x);
    return rho0 * (std::pow(1.0 + x, inv_gamma) - 1.0);
  }

  // rho^H_ba by the series alone: for callers that checked series_suffices() for their support.
  double series(double rbax, double rbay, double rbaz) const {
    return series(rho0 * (g.x() * rbax + g.y() * rbay + g.z() * rbaz) / b);
  }

  // Whether every separation up to `support` gives |x| < 0.05, where hydrostatic() takes the
  // series (with a margin for the rounding of x, so that both give the same value).
  bool series_suffices(double support) const { return rho0 * g.norm() * support / b < 0.049; }

  double term(double rho_a, double rho_b, double rho_h_ba, double f, double volume_b) const {
    return coef * ((rho_b - rho_a) - rho_h_ba) * (-f) * volume_b;
  }

 private:
  // rho0 [(1 + x)^(1/gamma) - 1] to x^4.
  double series(double x) const {
    const double k = inv_gamma;
    return rho0 * k * x *
           (1.0 + (k - 1.0) / 2.0 * x * (1.0 + (k - 2.0) / 3.0 * x * (1.0 + (k - 3.0) / 4.0 * x)));
  }
};

}  // namespace seiche::sph
