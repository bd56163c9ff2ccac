#include "sph/boundary/mdbc.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace seiche::sph {

namespace {

// The moment system of the first-order corrected interpolation at g in D dimensions (D = 2: the
// x-z plane), in lengths scaled by the support L so that its entries are of order one (det A is
// unchanged by the scaling: rows and columns of the gradient are multiplied by L and 1/L).
template <int D, class K>
GhostSample sample(const K& k, const FluidView& f, const Vec3& g) {
  using Matrix = Eigen::Matrix<double, D + 1, D + 1>;
  using Vector = Eigen::Matrix<double, D + 1, 1>;
  constexpr int axis[3] = {0, D == 2 ? 2 : 1, 2};  // the coordinates used, in order
  const double support = k.support(), support2 = support * support, inv_l = 1.0 / support;
  Matrix a = Matrix::Zero();
  Vector rhs = Vector::Zero();
  for_each_fluid_range(f.grids, g.x(), g.y(), g.z(), [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t b = begin; b < end; ++b) {
      const Vec3 s(f.x[b] - g.x(), f.y[b] - g.y(), f.z[b] - g.z());  // r_b - g
      const double r2 = s.squaredNorm();
      if (r2 >= support2) continue;
      const double r = std::sqrt(r2);
      const double w = k.w(r), fr = k.f(r), v = f.mass / f.rho[b];
      Vector row;  // [W, G_1 L, ..., G_D L], G = grad_g W(g - r_b) = (g - r_b) f
      Vector col;  // [1, s_1 / L, ..., s_D / L]
      row(0) = w;
      col(0) = 1.0;
      for (int i = 0; i < D; ++i) {
        row(i + 1) = -s[axis[i]] * fr * support;
        col(i + 1) = s[axis[i]] * inv_l;
      }
      a.noalias() += (v * row) * col.transpose();  // English et al. 2022, eq. 9
      rhs += f.mass * row;                         // eq. 10
    }
  });
  GhostSample out;
  out.kernel_sum = a(0, 0);
  if (!(a(0, 0) > 0.0)) return out;  // no fluid around g
  const double det = a.determinant();
  out.determinant = det;
  out.shepard_rho = rhs(0) / a(0, 0);
  if (std::abs(det) >= kMdbcDeterminantLimit) {  // first order, eq. 8
    const Vector u = a.partialPivLu().solve(rhs);
    out.rho = u(0);
    for (int i = 0; i < D; ++i) out.grad[axis[i]] = u(i + 1) * inv_l;
    out.order = GhostOrder::first;
  } else {  // Shepard, eq. 11
    out.rho = out.shepard_rho;
    out.order = GhostOrder::zeroth;
  }
  return out;
}

}  // namespace

GhostSample sample_ghost(const Kernel& kernel, const FluidView& fluid, const Vec3& g) {
  return std::visit(
      [&](const auto& k) {
        return fluid.dim == 2 ? sample<2>(k, fluid, g) : sample<3>(k, fluid, g);
      },
      kernel);
}

// English et al. 2022, eq. 12: rho(q) = rho_g + (q - g) . grad rho_g.
double extrapolate(const GhostSample& s, const Vec3& g, const Vec3& q, double rho0) {
  if (s.order == GhostOrder::none) return rho0;
  return s.rho + (q - g).dot(s.grad);
}

namespace {

template <int D, class K>
void densities(const K& k, const FluidView& fluid, const BoundaryView& b, double rho0,
               double* rho) {
  const auto nb = static_cast<std::ptrdiff_t>(b.nb);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t a = 0; a < nb; ++a) {
    const Vec3 r(b.x[a], b.y[a], b.z[a]);
    const Vec3 g = r + 2.0 * b.distance[a] * Vec3(b.nx[a], b.ny[a], b.nz[a]);
    const GhostSample s = sample<D>(k, fluid, g);
    rho[a] = std::max(rho0, extrapolate(s, g, r, rho0));  // no tension on the wall (see header)
  }
}

}  // namespace

void mdbc_densities(const Kernel& kernel, const FluidView& fluid, const BoundaryView& b,
                    double rho0, double* rho) {
  std::visit(
      [&](const auto& k) {
        fluid.dim == 2 ? densities<2>(k, fluid, b, rho0, rho)
                       : densities<3>(k, fluid, b, rho0, rho);
      },
      kernel);
}

}  // namespace seiche::sph
