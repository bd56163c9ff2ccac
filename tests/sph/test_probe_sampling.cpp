// Probe histories of a fluid run (sph/fluid_histories.hpp, sph/probes.hpp):
// - rows at exactly t = k csv_interval, however the steps fall, each between the steps around it;
// - the initial row reads the water already there (no NaN at t = 0 inside water);
// - surface gauges: first_run gives the top of the water standing on the bottom, topmost the
//   highest water through an air gap. Reference: the geometric tops of the blocks, within dp/2
//   (the kernel-sum half level of a lattice lies within half a spacing of its geometric surface);
// - wall probes read the hydrostatic pressure rho0 g (H - z) on a wetted wall at t = 0 (the
//   hydrostatic start; first-order ghost interpolation, exact for a linear field: 1%), 0 on a
//   dry wall (never NaN), and a point off every wall is refused with its position.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../io/csv_rows.hpp"
#include "../io/temp_folder.hpp"
#include "core/error.hpp"
#include "fluid_case.hpp"
#include "sph/fluid_participant.hpp"

using namespace seiche;
using namespace seiche::sph;
namespace fs = std::filesystem;

namespace {

constexpr double dp = 0.02;

// Two more blocks at x = 0.3..0.5: water 0.06 deep on the floor, and a slab z = 0.2..0.3 above an
// air gap; gauge 1 over them, gauge 2 over the 0.3 m column.
std::string stacked_blocks(const std::string& mode) {
  return sph::test::small_dambreak_2d(dp, "", R"(
[[fluid.blocks]]
shape = "box"
min = [0.3, 0.0, 0.0]
max = [0.5, 0.0, 0.06]
[[fluid.blocks]]
shape = "box"
min = [0.3, 0.0, 0.2]
max = [0.5, 0.0, 0.3]
[probes]
pressure = [[0.1, 0.0, 0.1]]
surface = [[0.4, 0.0], [0.1, 0.0]]
surface_mode = ")" + mode + "\"\n");
}

class ProbeSampling : public seiche::test::TempFolder {
 protected:
  // Runs the case to t_end = 0.02 s with rows every 1.3e-3 s (no step lands on them).
  void run(const std::string& toml) {
    static const config::Schema schema = fluid_schema();
    const config::Document doc = config::Document::parse(toml, "test.toml", schema);
    FluidParticipant p(build_fluid(read_fluid_spec(doc.root())),
                       {.t_end = 0.02, .frame_interval = 0.01, .csv_interval = 1.3e-3}, dir_);
    p.start();
    while (!p.finished()) {
      p.advance(p.end_time());
      p.write_outputs(false);
    }
    p.finish();
  }
};

}  // namespace

TEST_F(ProbeSampling, RowsAtExactTimesAndWaterAtTheStart) {
  run(stacked_blocks("first_run"));
  const auto pressure = seiche::test::csv_rows(dir_ / "probes_pressure.csv");
  ASSERT_EQ(pressure.size(), 16u);  // 0, 1.3e-3, ..., 19.5e-3 (t_end 0.02 is no row time)
  for (std::size_t k = 0; k < pressure.size(); ++k) {
    EXPECT_NEAR(pressure[k][0], 1.3e-3 * static_cast<double>(k), 1e-12) << "row " << k;
    EXPECT_FALSE(std::isnan(pressure[k][1])) << "row " << k;
  }
  // Hydrostatic start: rho0 g (0.3 - 0.1) at the probe, within the Shepard interpolation of the
  // initial lattice (2%).
  EXPECT_NEAR(pressure[0][1], 1000.0 * 9.81 * 0.2, 0.02 * 1962.0);
  const auto surface = seiche::test::csv_rows(dir_ / "probes_surface.csv");
  EXPECT_NEAR(surface[0][1], 0.06, 0.5 * dp);
  EXPECT_NEAR(surface[0][2], 0.3, 0.5 * dp);
}

TEST_F(ProbeSampling, TopmostSeesWaterAboveAnAirGap) {
  run(stacked_blocks("topmost"));
  const auto surface = seiche::test::csv_rows(dir_ / "probes_surface.csv");
  EXPECT_NEAR(surface[0][1], 0.3, 0.5 * dp);
  EXPECT_NEAR(surface[0][2], 0.3, 0.5 * dp);
}

TEST_F(ProbeSampling, WallProbesReadTheHydrostaticPressureOnAWettedWall) {
  // Left wall x = 0 under the 0.3 m column; the bottom under it; the dry right wall x = 0.6.
  run(stacked_blocks("first_run") +
      "wall = [[0.0, 0.0, 0.05], [0.0, 0.0, 0.2], [0.1, 0.0, 0.0], [0.6, 0.0, 0.2]]\n");
  const auto rows = seiche::test::csv_rows(dir_ / "probes_wall.csv");
  ASSERT_FALSE(rows.empty());
  const double rho_g = 1000.0 * 9.81;
  EXPECT_NEAR(rows[0][1], rho_g * 0.25, 0.01 * rho_g * 0.25);
  EXPECT_NEAR(rows[0][2], rho_g * 0.10, 0.01 * rho_g * 0.25);
  EXPECT_NEAR(rows[0][3], rho_g * 0.30, 0.01 * rho_g * 0.30);
  for (const auto& row : rows) {
    EXPECT_EQ(row[4], 0.0) << "t = " << row[0];  // dry: the water has not reached x = 0.6
    for (double v : row) EXPECT_FALSE(std::isnan(v)) << "t = " << row[0];
  }
}

TEST_F(ProbeSampling, WallProbeOffEveryWallIsRefused) {
  try {
    run(stacked_blocks("first_run") + "wall = [[0.3, 0.0, 0.2]]\n");
    FAIL() << "a wall probe in the middle of the tank was accepted";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.toml:"), std::string::npos) << m;
    EXPECT_NE(m.find("wall probe 1 at (0.3, 0, 0.2) lies"), std::string::npos) << m;
    EXPECT_NE(m.find("move it onto the wall"), std::string::npos) << m;
  }
}

TEST_F(ProbeSampling, AveragingColumnsFollowEachProbe) {
  run(stacked_blocks("first_run") + "average_window = 0.0039\n");  // 3 rows of 1.3 ms
  std::ifstream in(dir_ / "probes_pressure.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t [s],p1@(0.1 0 0.1) [Pa],p1@(0.1 0 0.1) avg 3.9 ms [Pa]");
  const auto rows = seiche::test::csv_rows(dir_ / "probes_pressure.csv");
  ASSERT_GE(rows.size(), 4u);
  EXPECT_NEAR(rows[3][2], (rows[1][1] + rows[2][1] + rows[3][1]) / 3.0,
              1e-8 * std::abs(rows[3][2]));
}
