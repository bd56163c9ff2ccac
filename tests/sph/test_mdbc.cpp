// mDBC's ghost interpolation (sph/boundary/mdbc.hpp; English et al. 2022, eq. 8-12).
// Reference: exactness of the first-order corrected interpolation — a density field linear in
// space is reproduced at any point whose moment matrix is regular, whatever the particle
// arrangement (here a jittered lattice, full and truncated supports, every kernel). Tolerance:
// 1e-12 of rho0 for the value and 1e-12 rho0/support for the gradient — round-off of sums of ~30
// (2D) to ~150 (3D) terms of order one and of a 3x3 / 4x4 solve whose condition number is below
// 1e3 here, far above the 1e-6 that a missing term or a wrong sign gives.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sph/boundary/mdbc.hpp"
#include "sph/cell_grid.hpp"
#include "sph/registry.hpp"

using namespace seiche;
using namespace seiche::sph;

namespace {

// Fluid particles on a jittered lattice over [0, n dp]^dim, cell-sorted, with the density of the
// linear field rho0 + grad . r.
struct Cloud {
  std::vector<double> x, y, z, rho;
  double mass = 0.0;
};

constexpr double kRho0 = 1000.0;
constexpr double kDp = 0.01;

Cloud jittered(int dim, int n, const Vec3& grad, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  Cloud c;
  c.mass = kRho0 * std::pow(kDp, dim);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < (dim == 3 ? n : 1); ++j) {
      for (int i = 0; i < n; ++i) {
        const Vec3 r((i + 0.5 + u(rng)) * kDp, dim == 3 ? (j + 0.5 + u(rng)) * kDp : 0.0,
                     (k + 0.5 + u(rng)) * kDp);
        c.x.push_back(r.x()), c.y.push_back(r.y()), c.z.push_back(r.z());
        c.rho.push_back(kRho0 + grad.dot(r));
      }
    }
  }
  return c;
}

void sort_by(const CellGrid& g, std::vector<double>& a) {
  std::vector<double> out;
  for (std::uint32_t k : g.order()) out.push_back(a[k]);
  a = out;
}

// The cloud's grids (no boundary particles) with the cloud sorted by cell.
struct Sorted {
  CellGrid fluid, boundary;
  Cloud cloud;
  Sorted(int dim, double support, Cloud c)
      : fluid(dim, support, 2), boundary(dim, support, 2), cloud(std::move(c)) {
    fluid.bin(cloud.x, cloud.y, cloud.z);
    for (auto* a : {&cloud.x, &cloud.y, &cloud.z, &cloud.rho}) sort_by(fluid, *a);
    boundary.bin({}, {}, {});
  }
  Grids grids() const { return {fluid, boundary, 0}; }
};

class GhostInterpolation : public ::testing::TestWithParam<std::tuple<int, const char*>> {};

INSTANTIATE_TEST_SUITE_P(DimAndKernel, GhostInterpolation,
                         ::testing::Combine(::testing::Values(2, 3),
                                            ::testing::Values("wendland_c2", "cubic_spline",
                                                              "gaussian")));

}  // namespace

TEST_P(GhostInterpolation, ReproducesLinearFieldExactly) {
  const auto [dim, name] = GetParam();
  std::mt19937 rng(7);
  const double h = (std::string(name) == "gaussian" ? 1.0 : 1.5) * kDp;
  const Kernel kernel = make_kernel(kernels().value(name), dim, h);
  const double support = kernel_support(kernel);
  // A 2% density rise over a metre in each direction (the hydrostatic gradient is 0.05%/m).
  const Vec3 grad(20.0, dim == 3 ? -13.0 : 0.0, 31.0);
  const int n = dim == 3 ? 10 : 24;
  const Sorted s(dim, support, jittered(dim, n, grad, rng));
  const FluidView view{s.grids(),
                       s.cloud.x.data(),
                       s.cloud.y.data(),
                       s.cloud.z.data(),
                       s.cloud.rho.data(),
                       s.cloud.mass,
                       dim};
  const double side = n * kDp, mid = 0.5 * side;
  // Interior points, and points with a truncated support: near a face, an edge, a corner, and
  // on the cloud's surface (where a ghost point of a wall's first layer sits).
  std::vector<Vec3> points = {Vec3(mid, mid, mid),
                              Vec3(mid + 0.3 * kDp, mid, mid - 0.7 * kDp),
                              Vec3(0.5 * kDp, mid, mid),
                              Vec3(mid, mid, 0.2 * kDp),
                              Vec3(0.4 * kDp, mid, 0.4 * kDp),
                              Vec3(mid, mid, 0.0)};
  for (Vec3 g : points) {
    if (dim == 2) g.y() = 0.0;
    const GhostSample sample = sample_ghost(kernel, view, g);
    ASSERT_EQ(sample.order, GhostOrder::first) << "at " << g.transpose();
    EXPECT_NEAR(sample.rho, kRho0 + grad.dot(g), 1e-12 * kRho0) << "at " << g.transpose();
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(sample.grad[a], grad[a], 1e-12 * kRho0 / support) << "axis " << a;
    }
    // Extrapolated along a normal, as to a boundary particle dp/2 behind a wall.
    const Vec3 r = g - Vec3(0.0, 0.0, kDp);
    EXPECT_NEAR(extrapolate(sample, g, r, kRho0), kRho0 + grad.dot(r), 1e-12 * kRho0);
  }
}

// Too few neighbours for the moment matrix (one particle in the support: det A = 0): Shepard's
// value, which is the neighbour's density; none at all: no sample (the wall is dry: rho0).
TEST_P(GhostInterpolation, FallsBackToShepardThenToRestDensity) {
  const auto [dim, name] = GetParam();
  const Kernel kernel = make_kernel(kernels().value(name), dim, 1.5 * kDp);
  const double support = kernel_support(kernel);
  Cloud c;
  c.mass = kRho0 * std::pow(kDp, dim);
  c.x = {0.0, 1.0}, c.y = {0.0, 0.0}, c.z = {0.0, 1.0}, c.rho = {1003.5, 1001.0};
  const Sorted s(dim, support, c);
  const FluidView view{s.grids(),
                       s.cloud.x.data(),
                       s.cloud.y.data(),
                       s.cloud.z.data(),
                       s.cloud.rho.data(),
                       s.cloud.mass,
                       dim};
  const GhostSample one = sample_ghost(kernel, view, Vec3(0.3 * kDp, 0.0, 0.2 * kDp));
  EXPECT_EQ(one.order, GhostOrder::zeroth);
  EXPECT_DOUBLE_EQ(one.rho, 1003.5);
  EXPECT_EQ(one.grad, Vec3::Zero());
  const GhostSample none = sample_ghost(kernel, view, Vec3(0.5, 0.0, 0.5));
  EXPECT_EQ(none.order, GhostOrder::none);
  EXPECT_EQ(extrapolate(none, Vec3(0.5, 0.0, 0.5), Vec3::Zero(), kRho0), kRho0);
}
