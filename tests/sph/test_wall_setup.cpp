// Walls as the case file builds them (sph/setup.cpp): a solid obstacle keeps the fluid out of it
// (the core deeper than its layers too) and its particles in; mDBC gets each boundary particle's
// normal and surface distance, DBC carries none (its memory stays as it was); the per-wall summary
// states the layer count and the half-spacing offset; bad names and shapes are input errors.
// Reference: the geometry of the case (distances to the obstacle's surface).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "fluid_case.hpp"
#include "sph/wall_summary.hpp"

using namespace seiche;
using namespace seiche::sph;

namespace {

constexpr double kDp = 0.02;

// A 2D tank with a solid box obstacle x in [0.3, 0.42], z in [0, 0.12] (6 x 6 cells), under
// water, and extra TOML lines for [fluid.boundary].
std::string obstacle_case(const std::string& boundary) {
  return fmt::format(R"(
[domain]
dimensions = 2
min = [-0.1, 0.0, -0.1]
max = [0.7, 0.0, 0.5]
[fluid]
dp = {}
[fluid.boundary]
{}
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.6, 0.0, 0.3]
[[fluid.boundary.walls]]
name = "tank"
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.6, 0.0, 0.4]
[[fluid.boundary.walls]]
name = "block"
shape = "solid_box"
min = [0.3, 0.0, 0.0]
max = [0.42, 0.0, 0.12]
)",
                     kDp, boundary);
}

// Signed distance from p to the obstacle's surface (negative inside).
double to_obstacle(const ParticleSet& ps, std::size_t i) {
  const double dx = std::max(0.3 - ps.x[i], ps.x[i] - 0.42);
  const double dz = std::max(0.0 - ps.z[i], ps.z[i] - 0.12);
  if (dx <= 0.0 && dz <= 0.0) return std::max(dx, dz);
  return std::hypot(std::max(dx, 0.0), std::max(dz, 0.0));
}

std::string message_of(const std::string& toml) {
  try {
    test::make_case(toml);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(WallSetup, SolidObstacleKeepsTheFluidOutside) {
  const auto c = test::make_case(obstacle_case("condition = \"mdbc\""));
  const FluidSolver& s = *c.solver;
  const ParticleSet& ps = s.particles();
  ASSERT_EQ(s.walls().size(), 2u);
  const Wall& block = s.walls()[1];
  double nearest_fluid = INFINITY;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] == Kind::fluid) {
      nearest_fluid = std::min(nearest_fluid, to_obstacle(ps, i));
    } else if (ps.wall[i] == 1) {
      EXPECT_LT(to_obstacle(ps, i), 0.0) << "boundary particle " << ps.id[i] << " outside";
    }
  }
  // The fluid lattice is aligned with the obstacle: its first layer dp/2 in front of the faces.
  EXPECT_NEAR(nearest_fluid, 0.5 * kDp, 1e-9);
  // A skin of 2 layers (Wendland, h = 1.2 dp: support 2.4 dp) of the 6 x 6 cells, floor side too.
  EXPECT_EQ(s.params().boundary.layers, 2);
  EXPECT_EQ(block.count, 36 - 4);
}

TEST(WallSetup, NormalsOnlyUnderMdbc) {
  const auto dbc = test::make_case(obstacle_case(""));
  EXPECT_TRUE(dbc.solver->particles().nx.empty());
  const auto mdbc = test::make_case(obstacle_case("condition = \"mdbc\""));
  const ParticleSet& ps = mdbc.solver->particles();
  ASSERT_TRUE(ps.has_wall_geometry());
  for (std::size_t i = 0; i < ps.boundary_count(); ++i) {
    EXPECT_NEAR(std::hypot(ps.nx[i], ps.ny[i], ps.nz[i]), 1.0, 1e-12);
    EXPECT_GE(ps.wall_distance[i], 0.5 * kDp - 1e-12);
  }
}

TEST(WallSetup, SummaryStatesLayersAndOffset) {
  const auto c = test::make_case(obstacle_case("condition = \"mdbc\"\nlayers = 3"));
  const auto lines = describe_walls(*c.solver);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("wall \"tank\": box tank (fluid inside, open top)"), std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("wall \"block\": solid box (fluid outside"), std::string::npos)
      << lines[1];
  for (const auto& l : lines) {
    EXPECT_NE(l.find("in 3 layers at (k + 1/2) dp = 10, 30, 50 mm behind its surface"),
              std::string::npos)
        << l;
    EXPECT_NE(l.find("condition mdbc"), std::string::npos) << l;
  }
}

TEST(WallSetup, BadInputIsAnInputError) {
  EXPECT_NE(message_of(obstacle_case("condition = \"ghost\"")).find("unknown condition \"ghost\""),
            std::string::npos);
  std::string toml = obstacle_case("");
  toml +=
      "[[fluid.boundary.walls]]\nshape = \"solid_cylinder\"\nbase = [0.1, 0.0, 0.0]\n"
      "radius = -0.05\nheight = 0.1\n";
  EXPECT_NE(message_of(toml).find("out of range: must be > 0"), std::string::npos);
  std::string thin = obstacle_case("");
  thin +=
      "[[fluid.boundary.walls]]\nshape = \"solid_cylinder\"\nbase = [0.1, 0.0, 0.0]\n"
      "radius = 0.005\nheight = 0.1\n";
  EXPECT_NE(message_of(thin).find("must be at least dp"), std::string::npos);
}
