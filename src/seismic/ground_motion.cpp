#include "seismic/ground_motion.hpp"

#include <algorithm>

namespace seiche::seismic {

// d = r D, v = r' D + r D', a = r'' D + 2 r' D' + r D'' (the product rule).
Scalar3 AnalyticMotion::at(double t) const {
  const Scalar3 r = envelope.at(t);
  if (r.f == 0.0 && r.df == 0.0 && r.ddf == 0.0) return {};
  const Scalar3 s = std::visit([t](const auto& shape) { return shape.at(t); }, shape);
  return {r.f * s.f, r.df * s.f + r.f * s.df, r.ddf * s.f + 2.0 * r.df * s.df + r.f * s.ddf};
}

SampledMotion::SampledMotion(const Record& r, double start, double ramp) {
  const Envelope up{ramp};
  r_.source = r.source;
  if (r.a.front() != 0.0) r_.t.push_back(start - r.min_step()), r_.a.push_back(0.0);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double t = start + r.t[i] - r.t.front();
    r_.t.push_back(t);
    r_.a.push_back(ramp > 0.0 ? up.at(t).f * r.a[i] : r.a[i]);
  }
  integrate(r_, v_, d_);
}

// Within [t_i, t_i+1], tau = t - t_i, a linear: a = a_i + s tau, s = (a_i+1 - a_i) / h,
// v = v_i + a_i tau + s tau^2 / 2, d = d_i + v_i tau + a_i tau^2 / 2 + s tau^3 / 6.
Scalar3 SampledMotion::at(double t) const {
  const std::vector<double>&T = r_.t, &A = r_.a;
  if (T.empty() || t <= T.front()) return {};
  if (t >= T.back()) {
    const double tau = t - T.back();
    return {d_.back() + v_.back() * tau, v_.back(), 0.0};
  }
  const auto i = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
  const double tau = t - T[i], s = (A[i + 1] - A[i]) / (T[i + 1] - T[i]);
  return {d_[i] + v_[i] * tau + A[i] * tau * tau / 2.0 + s * tau * tau * tau / 6.0,
          v_[i] + A[i] * tau + s * tau * tau / 2.0, A[i] + s * tau};
}

Scalar3 Component::at(double t) const {
  return std::visit([t](const auto& m) { return m.at(t); }, motion);
}

Vec3 GroundMotion::acceleration(double t) const {
  Vec3 a = Vec3::Zero();
  for (const Component& c : components_) a += c.direction * c.at(t).ddf;
  return a;
}

Kinematics GroundMotion::at(double t) const {
  Kinematics k;
  for (const Component& c : components_) {
    const Scalar3 s = c.at(t);
    k.d += c.direction * s.f;
    k.v += c.direction * s.df;
    k.a += c.direction * s.ddf;
  }
  return k;
}

}  // namespace seiche::seismic
