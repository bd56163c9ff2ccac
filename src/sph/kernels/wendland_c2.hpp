#pragma once
// Wendland C2 kernel, support 2h (Wendland 1995; as in DualSPHysics, Crespo et al. 2015, eq. 4):
//   W(q) = a_d (1 - q/2)^4 (2q + 1),  0 <= q <= 2,  q = r/h
//   a_d = 7 / (4 pi h^2) in 2D, 21 / (16 pi h^3) in 3D.
//   (1/r) dW/dr = -5 a_d / h^2 (1 - q/2)^3.
#include <algorithm>
#include <numbers>

namespace seiche::sph {

struct WendlandC2 {
  double h = 1.0;
  double inv_h = 1.0;
  double alpha = 1.0;

  WendlandC2(int dim, double h_) : h(h_), inv_h(1.0 / h_) {
    alpha = dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                     : 21.0 / (16.0 * std::numbers::pi * h * h * h);
  }
  double support() const { return 2.0 * h; }

  // Compact support is tested on r itself: q = r * inv_h can round to just below 2 at r = 2h.
  double w(double r) const {
    if (r >= 2.0 * h) return 0.0;
    const double q = r * inv_h;
    const double s = std::max(1.0 - 0.5 * q, 0.0);
    const double s2 = s * s;
    return alpha * s2 * s2 * (2.0 * q + 1.0);
  }

  // Without a branch (the force pass's pair loop vectorises over it).
  double f(double r) const {
    const double q = r * inv_h;
    const double s = std::max(1.0 - 0.5 * q, 0.0);
    const double inside = -5.0 * alpha * inv_h * inv_h * s * s * s;
    return r >= 2.0 * h ? 0.0 : inside;
  }
};

}  // namespace seiche::sph
