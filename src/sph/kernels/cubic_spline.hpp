#pragma once
// Cubic B-spline kernel, support 2h (Monaghan & Lattanzio 1985; Liu & Liu, "Smoothed Particle
// Hydrodynamics", 2003, eq. 3.6):
//   W(q) = a_d [1 - 1.5 q^2 + 0.75 q^3]  (0 <= q < 1),  a_d 0.25 (2 - q)^3  (1 <= q < 2),  q = r/h
//   a_d = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D.
// Known limitation: pairing instability at h/dp above about 1.5 (use Wendland C2 there).
#include <algorithm>
#include <numbers>

namespace seiche::sph {

struct CubicSpline {
  double h = 1.0;
  double inv_h = 1.0;
  double alpha = 1.0;  // a_d

  CubicSpline(int dim, double h_) : h(h_), inv_h(1.0 / h_) {
    alpha =
        dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h * h) : 1.0 / (std::numbers::pi * h * h * h);
  }
  double support() const { return 2.0 * h; }

  // Compact support is tested on r itself: q = r * inv_h can round to just below 2 at r = 2h.
  double w(double r) const {
    if (r >= 2.0 * h) return 0.0;
    const double q = r * inv_h;
    if (q >= 1.0) {
      const double s = std::max(2.0 - q, 0.0);
      return alpha * 0.25 * s * s * s;
    }
    return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  }

  // (1/r) dW/dr, so that grad_a W_ab = (r_a - r_b) * f(r); finite as r -> 0. Both pieces are
  // computed and one is selected (no branch: the force pass's pair loop vectorises over it).
  double f(double r) const {
    const double q = r * inv_h;
    const double c = alpha * inv_h * inv_h;
    const double s = std::max(2.0 - q, 0.0);
    const double outer = -0.75 * c * s * s / std::max(q, 1.0);  // 1 <= q < 2
    const double inner = c * (-3.0 + 2.25 * q);                 // q < 1
    return r >= 2.0 * h ? 0.0 : (q >= 1.0 ? outer : inner);
  }
};

}  // namespace seiche::sph
