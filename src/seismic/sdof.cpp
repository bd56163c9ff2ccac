#include "seismic/sdof.hpp"

#include <cmath>
#include <stdexcept>

namespace seiche::seismic {

namespace {

// Recurrence u_{i+1} = A u_i + B v_i + C p_i + D p_{i+1} (and A'..D' for v) for a load p per
// unit mass, linear over a step h (Chopra 2012, Table 5.2.1, with k = w^2).
struct Coefficients {
  double A, B, C, D, Ap, Bp, Cp, Dp;
};

Coefficients coefficients(double w, double z, double h) {
  const double s1 = std::sqrt(1.0 - z * z), wd = w * s1, k = w * w;
  const double e = std::exp(-z * w * h), s = std::sin(wd * h), c = std::cos(wd * h);
  const double zs = z / s1, r = 2.0 * z / (w * h);
  Coefficients q{};
  q.A = e * (zs * s + c);
  q.B = e * s / wd;
  q.C = (r + e * (((1.0 - 2.0 * z * z) / (wd * h) - zs) * s - (1.0 + r) * c)) / k;
  q.D = (1.0 - r + e * ((2.0 * z * z - 1.0) / (wd * h) * s + r * c)) / k;
  q.Ap = -e * (w / s1) * s;
  q.Bp = e * (c - zs * s);
  q.Cp = (-1.0 / h + e * ((w / s1 + zs / h) * s + c / h)) / k;
  q.Dp = (1.0 - e * (zs * s + c)) / (k * h);
  return q;
}

}  // namespace

std::vector<double> sdof_displacement(const Record& r, double period, double damping) {
  if (!(period > 0.0) || !(damping >= 0.0 && damping < 1.0)) {
    throw std::invalid_argument("sdof_displacement: period > 0 and 0 <= damping < 1");
  }
  const double w = 2.0 * M_PI / period;
  std::vector<double> u(r.t.size(), 0.0);
  double v = 0.0, h_last = -1.0;
  Coefficients q{};
  for (std::size_t i = 0; i + 1 < r.t.size(); ++i) {
    const double h = r.t[i + 1] - r.t[i];
    if (h != h_last) q = coefficients(w, damping, h), h_last = h;
    const double p0 = -r.a[i], p1 = -r.a[i + 1];
    u[i + 1] = q.A * u[i] + q.B * v + q.C * p0 + q.D * p1;
    v = q.Ap * u[i] + q.Bp * v + q.Cp * p0 + q.Dp * p1;
  }
  return u;
}

SpectralOrdinate spectral_ordinate(const Record& r, double period, double damping) {
  const std::vector<double> u = sdof_displacement(r, period, damping);
  SpectralOrdinate s;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (std::abs(u[i]) > s.displacement) s.displacement = std::abs(u[i]), s.time = r.t[i];
  }
  const double w = 2.0 * M_PI / period;
  s.pseudo_velocity = w * s.displacement;
  s.pseudo_acceleration = w * w * s.displacement;
  return s;
}

}  // namespace seiche::seismic
