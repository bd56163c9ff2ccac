// The fluid's case read once into plain values (sph/fluid_spec.hpp) and the particles generated
// from those values alone (sph/setup.hpp): the spec of a small case holds what the case file
// says, an unknown name in the case lists the names of its table, and an error found at
// generation, after the case file's views are gone, still names the file:line:column of the
// block's or wall's `shape` key.
// Reference: the case text itself (values, positions of its lines) and the documented defaults
// (docs/case-file.md: c0 = c0_coef sqrt(|g| h_swl) with c0_coef = 10, h_swl the height of the
// fluid blocks); the lattice of spacing dp starts dp/2 inside a block (geometry/lattice.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "config/document.hpp"
#include "core/error.hpp"
#include "sph/fluid_spec.hpp"
#include "sph/registry.hpp"
#include "sph/schema.hpp"
#include "sph/setup.hpp"

using namespace seiche;
using namespace seiche::sph;

namespace {

const std::string kDomain2d = R"(
[domain]
dimensions = 2
min = [-0.1, 0.0, -0.1]
max = [0.7, 0.0, 0.5]
)";

const std::string kCase = kDomain2d + R"(
[fluid]
dp = 0.02
h_coef = 1.5
kernel = "cubic_spline"
initial_pressure = "zero"
gravity = [0.0, 1.0, -9.81]
[fluid.boundary]
condition = "mdbc"
layers = 2
staggered = true
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.2, 0.0, 0.3]
[[fluid.blocks]]
shape = "polygon"
vertices = [[0.3, 0.0], [0.5, 0.0], [0.3, 0.1]]
[[fluid.boundary.walls]]
name = "tank"
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.6, 0.0, 0.4]
[[fluid.boundary.walls]]
shape = "plane"
origin = [0.25, 0.0, 0.0]
u = [0.0, 0.0, 0.2]
normal = [-1.0, 0.0, 0.0]
edges = "exact"
motion = "oscillating"
amplitude = [0.01, 0.0, 0.0]
frequency = 2.0
[probes]
pressure = [[0.1, 0.0, 0.05]]
surface = [[0.1, 0.0]]
)";

FluidSpec spec_of(const std::string& toml) {
  static const config::Schema schema = fluid_schema();
  const config::Document doc = config::Document::parse(toml, "test.toml", schema);
  return read_fluid_spec(doc.root());  // the document (and its views) end here
}

::testing::AssertionResult holds(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not hold \"" << part << "\"";
}

::testing::AssertionResult starts_with(const std::string& text, const std::string& start) {
  if (text.rfind(start, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\" does not start with \"" << start << "\"";
}

std::string error_of(const std::string& toml) {
  try {
    build_fluid(spec_of(toml));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

// "test.toml:LINE:9: [key]": where the value of the n-th (from 0) `shape = ...` line of `toml`
// starts (toml++ counts lines and columns from 1; the value follows `shape = `).
std::string shape_origin(const std::string& toml, int n, const std::string& key) {
  std::istringstream lines(toml);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.rfind("shape = ", 0) == 0 && n-- == 0) {
      return "test.toml:" + std::to_string(number) + ":9: [" + key + "]";
    }
  }
  return "no shape line " + std::to_string(n);
}

TEST(FluidSpec, HoldsTheValuesOfTheCase) {
  const FluidSpec s = spec_of(kCase);
  const FluidParams& p = s.params;
  EXPECT_EQ(p.dim, 2);
  EXPECT_EQ(p.dp, 0.02);
  EXPECT_EQ(p.h, 1.5 * 0.02);
  EXPECT_EQ(p.kernel, KernelType::cubic_spline);
  EXPECT_EQ(p.initial_pressure, InitialPressure::zero);
  EXPECT_EQ(p.gravity, Vec3(0.0, 0.0, -9.81));  // 2D: no y component
  EXPECT_EQ(p.domain_max, Vec3(0.7, 0.0, 0.5));
  EXPECT_EQ(p.boundary.condition, BoundaryCondition::mdbc);
  EXPECT_TRUE(p.boundary.staggered);
  EXPECT_EQ(s.layers, 2);
  EXPECT_EQ(p.h_swl, 0.3);  // the blocks span z in [0, 0.3]
  EXPECT_EQ(p.z_surface, 0.3);
  EXPECT_DOUBLE_EQ(p.c0, 10.0 * std::sqrt(9.81 * 0.3));

  ASSERT_EQ(s.blocks.size(), 2u);
  const auto& box = std::get<geometry::Box>(s.blocks[0].region);
  EXPECT_EQ(box.max, Vec3(0.2, 0.0, 0.3));
  const geometry::Box bounds = bounding_box(s.blocks[1].region);
  EXPECT_EQ(bounds.min, Vec3(0.3, 0.0, 0.0));
  EXPECT_EQ(bounds.max, Vec3(0.5, 0.0, 0.1));
  EXPECT_EQ(s.blocks[1].origin.where(), shape_origin(kCase, 1, "fluid.blocks[1].shape"));

  ASSERT_EQ(s.walls.size(), 2u);
  EXPECT_EQ(s.walls[0].name, "tank");
  EXPECT_TRUE(std::get<geometry::TankBoxSurface>(s.walls[0].surface).open_top);  // the default
  EXPECT_EQ(s.walls[0].motion, MotionType::fixed);
  EXPECT_EQ(s.walls[1].name, "wall2");
  EXPECT_FALSE(std::get<geometry::PlaneSurface>(s.walls[1].surface).plane.extend_edges);
  EXPECT_EQ(s.walls[1].motion, MotionType::oscillating);
  EXPECT_EQ(s.walls[1].amplitude, Vec3(0.01, 0.0, 0.0));
  EXPECT_EQ(s.walls[1].frequency, 2.0);
  EXPECT_EQ(s.walls[1].origin.where(), shape_origin(kCase, 3, "fluid.boundary.walls[1].shape"));

  ASSERT_EQ(s.probes.pressure.size(), 1u);
  EXPECT_EQ(s.probes.pressure[0], Vec3(0.1, 0.0, 0.05));
  ASSERT_EQ(s.probes.surface.size(), 1u);
  EXPECT_EQ(s.probes.min_kernel_sum, 0.5);
}

TEST(FluidSpec, BuildsTheParticlesFromTheSpecAlone) {
  const FluidSetup setup = build_fluid(spec_of(kCase));
  EXPECT_EQ(setup.params.boundary.layers, 2);  // as given
  ASSERT_EQ(setup.walls.size(), 2u);
  EXPECT_EQ(setup.walls[1].name, "wall2");
  EXPECT_NE(setup.walls[1].driver, nullptr);  // oscillating
  // The box block's 10 x 15 particles and the polygon's; mDBC: every boundary particle has its
  // normal.
  std::size_t fluid = 0;
  for (auto k : setup.particles.kind) fluid += k == Kind::fluid ? 1 : 0;
  EXPECT_GT(fluid, 150u);
  EXPECT_EQ(setup.particles.nx.size(), setup.particles.size() - fluid);
}

TEST(FluidSpec, UnknownNamesInTheCaseListTheNamesOfTheirTable) {
  const auto refused = [](const std::string& from, const std::string& to) {
    std::string toml = kCase;
    toml.replace(toml.find(from), from.size(), to);
    try {
      spec_of(toml);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_TRUE(holds(refused("\"cubic_spline\"", "\"spline\""),
                    "; valid: " + core::join(kernels().names())));
  EXPECT_TRUE(
      holds(refused("\"zero\"", "\"nil\""), "; valid: " + core::join(initial_pressures().names())));
  EXPECT_TRUE(holds(refused("\"polygon\"", "\"triangle\""),
                    "; valid: " + core::join(block_shapes().names())));
  EXPECT_TRUE(
      holds(refused("\"plane\"", "\"sheet\""), "; valid: " + core::join(wall_shapes().names())));
  EXPECT_TRUE(
      holds(refused("\"exact\"", "\"trimmed\""), "; valid: " + core::join(plane_edges().names())));
  EXPECT_TRUE(holds(refused("\"oscillating\"", "\"shaking\""),
                    "; valid: " + core::join(motion_types().names())));
}

// Two boxes on the 0.02 m lattice, the second shifted by 0.1 m in x: their columns at x = 0.11 ...
// 0.19 m coincide, 5 of the second's 10 columns, 75 of its 150 particles.
TEST(FluidSpec, OverlappingBlocksAreRefusedAtTheSecondBlocksShape) {
  const std::string toml = kDomain2d + R"(
[fluid]
dp = 0.02
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.2, 0.0, 0.3]
[[fluid.blocks]]
shape = "box"
min = [0.1, 0.0, 0.0]
max = [0.3, 0.0, 0.3]
)";
  EXPECT_EQ(error_of(toml), shape_origin(toml, 1, "fluid.blocks[1].shape") +
                                " this fluid block overlaps fluid.blocks[0] (75 of its 150 "
                                "particles lie inside it); make the blocks touch without "
                                "overlapping, or merge them into one");
}

// The block reaches x = 0.8 m, the domain only 0.7 m: its first particle beyond, at
// x = 0.7 + dp/2, z = dp/2, is named.
TEST(FluidSpec, FluidOutsideTheDomainIsRefusedAtItsBlocksShape) {
  const std::string toml = kDomain2d + R"(
[fluid]
dp = 0.02
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.2, 0.0, 0.3]
[[fluid.blocks]]
shape = "box"
min = [0.4, 0.0, 0.0]
max = [0.8, 0.0, 0.3]
)";
  EXPECT_TRUE(starts_with(error_of(toml), shape_origin(toml, 1, "fluid.blocks[1].shape") +
                                              " fluid at (0.71, 0, 0.01) lies outside the "
                                              "[domain]"));
}

// An L of arms dp long and dp/10 thick: the only lattice point of its bounding box, (dp/2, dp/2),
// lies outside it.
TEST(FluidSpec, ABlockWithoutParticlesIsRefusedAtItsShape) {
  const std::string toml = kDomain2d + R"(
[fluid]
dp = 0.02
[[fluid.blocks]]
shape = "polygon"
vertices = [[0.0, 0.0], [0.02, 0.0], [0.02, 0.002], [0.002, 0.002], [0.002, 0.02], [0.0, 0.02]]
)";
  EXPECT_EQ(error_of(toml), shape_origin(toml, 0, "fluid.blocks[0].shape") +
                                " this fluid block holds no particle at this dp");
}

TEST(FluidSpec, APolylineWallIn3DIsRefusedAtItsShape) {
  const std::string toml = R"(
[domain]
min = [-0.1, -0.1, -0.1]
max = [0.7, 0.5, 0.5]
[fluid]
dp = 0.05
[[fluid.blocks]]
shape = "box"
min = [0.0, 0.0, 0.0]
max = [0.2, 0.2, 0.3]
[[fluid.boundary.walls]]
shape = "polyline"
vertices = [[0.0, 0.0], [0.6, 0.0]]
)";
  const std::string where = shape_origin(toml, 1, "fluid.boundary.walls[0].shape");
  const std::string message = error_of(toml);
  EXPECT_TRUE(starts_with(message, where));
  EXPECT_TRUE(holds(message, "a polyline wall is for 2D cases ([domain] dimensions = 2)"));
}

}  // namespace
