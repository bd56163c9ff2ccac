#include "seismic/baseline.hpp"

#include <Eigen/Dense>

#include "core/error.hpp"
#include "core/strings.hpp"

namespace seiche::seismic {

std::vector<std::string> baseline_names() {
  return {"none", "constant", "linear", "quadratic"};
}

int baseline_degree(const std::string& name) {
  const auto names = baseline_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i) - 1;
  }
  throw core::InputError("unknown baseline correction \"" + name + "\"; use " + core::join(names));
}

// Q(t) = sum_k c_k T tau^(k+1) / (k+1) with tau = (t - t0) / T; q(t) = sum_k c_k tau^k.
void correct_baseline(Record& r, int degree) {
  if (degree < 0 || r.t.size() < 2) return;
  std::vector<double> v, d;
  integrate(r, v, d);
  const auto n = static_cast<Eigen::Index>(r.t.size());
  const double t0 = r.t.front(), T = r.duration();
  Eigen::MatrixXd A(n, degree + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double tau = (r.t[static_cast<std::size_t>(i)] - t0) / T;
    for (int k = 0; k <= degree; ++k) A(i, k) = T * std::pow(tau, k + 1) / (k + 1);
    b[i] = v[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double tau = (r.t[i] - t0) / T;
    double q = 0.0;
    for (int k = degree; k >= 0; --k) q = q * tau + c[k];
    r.a[i] -= q;
  }
}

}  // namespace seiche::seismic
