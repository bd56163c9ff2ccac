#pragma once
// The smoothing kernels, a closed set chosen once at set-up (docs/architecture.md: a std::variant
// where the call is hot). Every kernel offers support(), w(r) and f(r) = (1/r) dW/dr.
// Adding a kernel: one header in kernels/, its value in KernelType (params.hpp), its name and its
// make_kernel arm in registry.cpp.
#include <variant>

#include "sph/kernels/cubic_spline.hpp"
#include "sph/kernels/gaussian.hpp"
#include "sph/kernels/wendland_c2.hpp"
#include "sph/params.hpp"

namespace seiche::sph {

using Kernel = std::variant<WendlandC2, CubicSpline, Gaussian>;

// The kernel of a choice (its name: registry.cpp, kernels()).
Kernel make_kernel(KernelType type, int dim, double h);

inline double kernel_support(const Kernel& k) {
  return std::visit([](const auto& kk) { return kk.support(); }, k);
}

}  // namespace seiche::sph
