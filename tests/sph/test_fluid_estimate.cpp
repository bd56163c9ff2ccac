// sph/fluid_estimate: the counts of a FluidSpec against the particles the generators make.
// Reference: geometry::fill_* and the wall generators (geometry/walls.hpp, obstacles.hpp) on
// the same shapes — the counted lattice must equal the generated one exactly; the boundary
// estimate (layer volume / dp^dim) is held to the tolerance stated at each test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "geometry/lattice.hpp"
#include "geometry/obstacles.hpp"
#include "geometry/walls.hpp"
#include "sph/fluid_estimate.hpp"

namespace seiche::sph {
namespace {

using geometry::Box;
using geometry::Cylinder;
using geometry::Polygon;
using geometry::Vec2;

std::int64_t counted(const BlockRegion& region, double dp, int dim) {
  bool exact = true;
  const std::int64_t n = lattice_count(region, dp, dim, exact);
  EXPECT_TRUE(exact);
  return n;
}

TEST(FluidEstimate, CylinderLatticeCountedExactly) {
  for (const double dp : {0.01, 0.013, 0.037}) {
    for (const double r : {0.1, 0.25, 0.333}) {
      const Cylinder c{Vec3(0.31, -0.07, 0.2), r, 0.4};
      EXPECT_EQ(counted(c, dp, 3), std::ssize(geometry::fill_cylinder(c, dp, 3)))
          << "dp " << dp << ", r " << r;
      EXPECT_EQ(counted(c, dp, 2), std::ssize(geometry::fill_cylinder(c, dp, 2)));
    }
  }
}

TEST(FluidEstimate, PolygonLatticeCountedExactly) {
  const std::vector<Polygon> polygons = {
      {{Vec2(0, 0), Vec2(1, 0), Vec2(0, 0.6)}, 0.0, 0.3},                          // triangle
      {{Vec2(0, 0), Vec2(0.8, 0), Vec2(0.8, 0.2), Vec2(0.3, 0.2), Vec2(0.3, 0.7),  // L
        Vec2(0, 0.7)},
       0.0, 0.2},
      {{Vec2(0.1, 0.0), Vec2(0.9, 0.13), Vec2(0.7, 0.61), Vec2(-0.05, 0.4)}, -0.1, 0.1}};
  for (const Polygon& p : polygons) {
    for (const double dp : {0.01, 0.017, 0.05}) {
      EXPECT_EQ(counted(p, dp, 3), std::ssize(geometry::fill_polygon(p, dp, 3))) << "dp " << dp;
      EXPECT_EQ(counted(p, dp, 2), std::ssize(geometry::fill_polygon(p, dp, 2))) << "dp " << dp;
    }
  }
}

// Past max_exact_rows rows a curved block is measure / dp^dim, and says so.
TEST(FluidEstimate, HugeCurvedBlockFallsBackToItsVolume) {
  const Cylinder c{Vec3::Zero(), 1.0, 1e-6};
  const double dp = 2.0 / (2.0 * max_exact_rows);  // 2·max_exact_rows rows across
  bool exact = true;
  const std::int64_t n = lattice_count(c, dp, 3, exact);
  EXPECT_FALSE(exact);
  const double volume_count = geometry::measure(c, 3) / std::pow(dp, 3);
  EXPECT_NEAR(static_cast<double>(n), volume_count, 1e-12 * volume_count);  // rounding only
}

void expect_near_count(const char* what, double estimate, std::size_t real, double tolerance) {
  const double error = std::abs(estimate - static_cast<double>(real)) / static_cast<double>(real);
  std::printf("%s: estimate %.0f, real %zu (%.1f%%)\n", what, estimate, real, 100.0 * error);
  EXPECT_LE(error, tolerance) << what;
}

// Exact (tolerance 0.1%): the layer volume of the snapped sides counts every particle of the
// faces and their extensions, corners included; sides that are not multiples of dp (0.61 m at
// dp = 0.02 m) too.
TEST(FluidEstimate, BoxTankExact) {
  const Box box{Vec3::Zero(), Vec3(1.2, 0.8, 0.61)};
  for (const int layers : {1, 2, 3}) {
    for (const int dim : {2, 3}) {
      for (const bool open : {true, false}) {
        const geometry::WallLayers l{layers, false};
        expect_near_count("box tank",
                          wall_particles(geometry::TankBoxSurface{box, open}, 0.02, dim, layers),
                          geometry::box_walls(box, 0.02, dim, l, open).size(), 1e-3);
      }
    }
  }
}

// Tolerance 2%: rings hold the most points whose chord is at least dp (fewer than 2πr/dp), the
// bottom disc in rings too (0.7% here); a solid box and a plane are exact.
TEST(FluidEstimate, CylinderTankSolidsAndPlaneWithinTwoPercent) {
  const Cylinder c{Vec3(0.5, 0.5, 0.0), 0.3, 0.5};
  const geometry::WallLayers l{2, false};
  expect_near_count("cylinder tank",
                    wall_particles(geometry::TankCylinderSurface{c, true}, 0.02, 3, 2),
                    geometry::cylinder_walls(c, 0.02, 3, l, true).size(), 0.02);
  const geometry::SolidBox sb{{Vec3(0.2, 0.2, 0.0), Vec3(0.5, 0.4, 0.3)}};
  expect_near_count("solid box", wall_particles(geometry::SolidBoxSurface{sb}, 0.02, 3, 2),
                    geometry::solid_box_walls(sb, 0.02, 3, l).size(), 0.02);
  const geometry::SolidCylinder sc{c, true, false};
  expect_near_count("solid cylinder",
                    wall_particles(geometry::SolidCylinderSurface{sc}, 0.02, 3, 2),
                    geometry::solid_cylinder_walls(sc, 0.02, 3, l).size(), 0.02);
  const geometry::Plane plane{Vec3::Zero(), Vec3(0.6, 0, 0), Vec3(0, 0.4, 0), Vec3(0, 0, 1)};
  expect_near_count("plane", wall_particles(geometry::PlaneSurface{plane}, 0.02, 3, 2),
                    geometry::plane_wall(plane, 0.02, 3, l).size(), 0.02);
}

}  // namespace
}  // namespace seiche::sph
