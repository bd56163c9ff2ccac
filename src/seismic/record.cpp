#include "seismic/record.hpp"

#include <algorithm>
#include <cmath>

namespace seiche::seismic {

double Record::operator()(double time) const {
  if (t.empty() || time < t.front() || time > t.back()) return 0.0;
  const auto hi = std::upper_bound(t.begin(), t.end(), time);
  if (hi == t.end()) return a.back();
  const auto i = static_cast<std::size_t>(hi - t.begin());
  const double w = (time - t[i - 1]) / (t[i] - t[i - 1]);
  return (1.0 - w) * a[i - 1] + w * a[i];
}

double Record::min_step() const {
  double h = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double s = t[i] - t[i - 1];
    if (i == 1 || s < h) h = s;
  }
  return h;
}

void integrate(const Record& r, std::vector<double>& v, std::vector<double>& d) {
  const std::size_t n = r.t.size();
  v.assign(n, 0.0);
  d.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = r.t[i + 1] - r.t[i];
    v[i + 1] = v[i] + 0.5 * h * (r.a[i] + r.a[i + 1]);
    d[i + 1] = d[i] + h * v[i] + h * h * (2.0 * r.a[i] + r.a[i + 1]) / 6.0;
  }
}

RecordSummary summarise(const Record& r) {
  RecordSummary s;
  if (r.t.empty()) return s;
  std::vector<double> v, d;
  integrate(r, v, d);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (std::abs(r.a[i]) > s.pga) s.pga = std::abs(r.a[i]), s.pga_time = r.t[i];
    s.pgv = std::max(s.pgv, std::abs(v[i]));
    s.pgd = std::max(s.pgd, std::abs(d[i]));
  }
  s.end_velocity = v.back();
  s.end_displacement = d.back();
  return s;
}

}  // namespace seiche::seismic
