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
  const double h = r.min_step();
  if (r.a.front() != 0.0) t_.push_back(start - h), a_.push_back(0.0);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double t = start + r.t[i] - r.t.front();
    t_.push_back(t);
    a_.push_back(ramp > 0.0 ? up.at(t).f * r.a[i] : r.a[i]);
  }
  Record ramped;
  ramped.t = t_;
  ramped.a = a_;
  integrate(ramped, v_, d_);
}

double SampledMotion::min_step() const {
  double h = 1e300;
  for (std::size_t i = 1; i < t_.size(); ++i) h = std::min(h, t_[i] - t_[i - 1]);
  return h;
}

// Within [t_i, t_i+1], tau = t - t_i, a linear: a = a_i + s tau, s = (a_i+1 - a_i) / h,
// v = v_i + a_i tau + s tau^2 / 2, d = d_i + v_i tau + a_i tau^2 / 2 + s tau^3 / 6.
Scalar3 SampledMotion::at(double t) const {
  if (t_.empty() || t <= t_.front()) return {};
  if (t >= t_.back()) {
    const double tau = t - t_.back();
    return {d_.back() + v_.back() * tau, v_.back(), 0.0};
  }
  const auto i =
      static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double tau = t - t_[i], s = (a_[i + 1] - a_[i]) / (t_[i + 1] - t_[i]);
  return {d_[i] + v_[i] * tau + a_[i] * tau * tau / 2.0 + s * tau * tau * tau / 6.0,
          v_[i] + a_[i] * tau + s * tau * tau / 2.0, a_[i] + s * tau};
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
