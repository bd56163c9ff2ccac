// Hydrostatic tank (2D, H/dp = 20) under mDBC, with DBC side by side: the wall pressure, i.e. the
// pressure of the boundary particles extrapolated to their wall surface points
// (sph/boundary/wall_pressure.hpp, English et al. 2022 eq. 12), along the side walls, the floor
// and at the bottom corners, after 1 s of settling.
//
// Reference: hydrostatics, p = rho0 g (H - z), H the initial depth (the bottom pressure is the
// weight over the area whatever the compression).
// Tolerance 2% of the local value where the depth is at least one kernel support 2h = 3 dp (2% of
// rho0 g 3 dp within a support of the free surface, where the interpolation is truncated by the
// surface and a relative error has no meaning: measured there +8% of 98 Pa, i.e. 8 Pa, at dp/2).
// Why 2%: the boundary condition is first-order consistent (exact for a linear field,
// test_mdbc.cpp); what remains is the fluid's own error, measured here: (a) its weak
// compressibility — the hydrostatic start puts hydrostatic densities on an uncompressed lattice, so
// V = m/rho is too small by P/(gamma B) and the discrete pressure gradient too steep by as much, an
// error ~ 7 g H / c0^2: +2.5% at the bottom with c0 = 10 sqrt(gH), +0.6% with 20 sqrt(gH) (used
// here, so that the test measures the boundary, not c0); (b) the gradient normalisation of Wendland
// C2 at h = 1.5 dp, 0.3%; (c) the slow vertical oscillation of the column, +-0.4% at t = 1 s.
// Sum 1.3%, bound 2%. Measured (2026-12-18): mDBC +0.9 ... +1.05% on every first-layer wall point
// below 3 dp depth, corners included; DBC +0.7% from the same fluid extrapolation but its own
// boundary particles read -73% one dp below the surface (DBC's density lags where the water is
// shallow).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fluid_case.hpp"
#include "sph/boundary/wall_pressure.hpp"

using namespace seiche;
using namespace seiche::sph;

namespace {

constexpr double kWidth = 0.5, kDepth = 0.4, kDp = 0.02, kG = 9.81, kRho0 = 1000.0;
constexpr double kSupport = 3.0 * kDp;  // 2h, h = 1.5 dp

std::string tank_case(const char* condition) {
  return fmt::format(R"(
[domain]
dimensions = 2
min = [-0.2, 0.0, -0.2]
max = [0.7, 0.0, 1.0]
[fluid]
dp = {0}
h_coef = 1.5
c0_coef = 20.0
[fluid.viscosity]
alpha = 0.02
[fluid.boundary]
condition = "{1}"
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [{2}, 0.0, {3}]
[[fluid.boundary.walls]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [{2}, 0.0, {4}]
)",
                     kDp, condition, kWidth, kDepth, 1.5 * kDepth);
}

double hydrostatic(double z) {
  return kRho0 * kG * (kDepth - z);
}

// The allowed error at depth H - z (see the header).
double tolerance(double z) {
  return 0.02 * kRho0 * kG * std::max(kDepth - z, kSupport);
}

struct Settled {
  test::FluidCase c;
  explicit Settled(const char* condition) : c(test::make_case(tank_case(condition))) {
    test::run_until(*c.solver, 1.0);
  }
  const FluidSolver& solver() const { return *c.solver; }
};

// The first-layer boundary particle nearest to the point dp/2 behind q along -n.
std::size_t first_layer_behind(const ParticleSet& ps, const Vec3& q, const Vec3& n, double d) {
  std::size_t best = 0;
  double best_d = INFINITY;
  for (std::size_t i = 0; i < ps.boundary_count(); ++i) {
    const double dist = (Vec3(ps.x[i], ps.y[i], ps.z[i]) - (q - d * n)).norm();
    if (dist < best_d) best_d = dist, best = i;
  }
  return best;
}

}  // namespace

// Every first-layer boundary particle (wall distance dp/2, or dp/sqrt(2) at a corner) under
// water: its pressure extrapolated to its wall point against hydrostatics.
TEST(MdbcTank, WallPressureIsHydrostaticEverywhereOnTheWall) {
  const Settled run("mdbc");
  const FluidSolver& s = run.solver();
  const ParticleSet& ps = s.particles();
  ASSERT_TRUE(ps.has_wall_geometry());
  int checked = 0, corners = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.boundary_count(); ++i) {
    if (ps.wall_distance[i] > 0.75 * kDp) continue;  // deeper layers
    const Vec3 n(ps.nx[i], ps.ny[i], ps.nz[i]);
    const Vec3 q = Vec3(ps.x[i], ps.y[i], ps.z[i]) + ps.wall_distance[i] * n;
    if (q.z() >= kDepth) continue;  // dry
    const WallSample w = boundary_wall_sample(s, i);
    EXPECT_EQ(w.order, GhostOrder::first) << "at " << q.transpose();
    EXPECT_NEAR(w.pressure, hydrostatic(q.z()), tolerance(q.z())) << "at " << q.transpose();
    if (kDepth - q.z() >= kSupport) {
      worst = std::max(worst, std::abs(w.pressure / hydrostatic(q.z()) - 1.0));
    }
    corners += std::abs(n.x()) > 0.1 && std::abs(n.z()) > 0.1 ? 1 : 0;
    ++checked;
  }
  EXPECT_EQ(corners, 2);                                                    // both bottom corners
  EXPECT_EQ(checked, 2 * static_cast<int>(std::lround(kDepth / kDp)) +      // side walls
                         static_cast<int>(std::lround(kWidth / kDp)) + 2);  // floor, corners
  std::printf("mDBC: %d wall points, largest error below 3 dp depth %.2f%%\n", checked,
              100.0 * worst);
}

// DBC and mDBC side by side at the same wall points: the boundary particle's own pressure (what
// the fluid next to it feels) against hydrostatics at the particle, and the pressure extrapolated
// to the wall surface. Printed for the record; asserted: mDBC within the tolerance everywhere.
TEST(MdbcTank, DbcAndMdbcSideBySide) {
  struct Point {
    Vec3 q, n;
    double d;
  };
  std::vector<Point> points;
  for (double z : {0.39, 0.35, 0.3, 0.2, 0.1, 0.05, 0.01}) {
    points.push_back({Vec3(0.0, 0.0, z), Vec3::UnitX(), 0.5 * kDp});
  }
  points.push_back({Vec3::Zero(), Vec3(1.0, 0.0, 1.0).normalized(), std::sqrt(0.5) * kDp});
  for (double x : {0.01, 0.05, 0.25})
    points.push_back({Vec3(x, 0.0, 0.0), Vec3::UnitZ(), 0.5 * kDp});
  const Settled dbc("dbc"), mdbc("mdbc");
  std::printf("wall point (x, z)   p_ref | DBC particle  wall | mDBC particle  wall   [Pa, %%]\n");
  for (const auto& p : points) {
    const double ref = hydrostatic(p.q.z());
    std::string line = fmt::format("({:.2f}, {:.2f}) {:7.1f}", p.q.x(), p.q.z(), ref);
    for (const Settled* run : {&dbc, &mdbc}) {
      const FluidSolver& s = run->solver();
      const std::size_t i = first_layer_behind(s.particles(), p.q, p.n, p.d);
      const double at = s.particles().z[i];
      const double own = s.eos().pressure(s.particles().rho[i]);
      const double wall = wall_sample(s, p.q, p.n, p.d).pressure;
      line += fmt::format(" | {:7.1f} ({:+6.2f}) {:7.1f} ({:+6.2f})", own,
                          100.0 * (own / hydrostatic(at) - 1.0), wall, 100.0 * (wall / ref - 1.0));
      if (run == &mdbc) {
        EXPECT_NEAR(wall, ref, tolerance(p.q.z())) << "mDBC at " << p.q.transpose();
      }
    }
    std::printf("%s\n", line.c_str());
  }
}
