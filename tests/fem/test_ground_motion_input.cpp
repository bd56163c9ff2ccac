// [[structure.ground_motion]] from a case file: a PEER .AT2 record shifted to its start time,
// scaled, along a normalised direction, with the ground at rest before and after it; a CSV
// record with a baseline correction; the analysis must be transient.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "casefile/case_schema.hpp"
#include "config/document.hpp"
#include "core/error.hpp"
#include "fem/case_builder.hpp"
#include "seismic/record.hpp"

using namespace seiche;
using namespace seiche::fem;

namespace {

namespace fs = std::filesystem;

// A 1 x 1 shell9 plate clamped at y = 0 with the given ground motion tables, records in `dir`
// (a row every step of a transient).
StructureCase build(const std::string& motions, const fs::path& dir,
                    const std::string& type = "transient") {
  const std::string text = R"(
[output]
csv_interval = 0.005
[structure.materials.steel]
E = 2.1e11
nu = 0.3
rho = 7850.0
[structure.mesh]
type = "rectangle"
element = "shell9"
lx = 1.0
ly = 1.0
nx = 1
ny = 1
thickness = 0.01
material = "steel"
[[structure.supports]]
set = "ymin"
type = "fixed"
)" + motions + R"(
[structure.analysis]
type = ")" + type + R"("
dt = 0.005
)";
  const config::Document doc = config::Document::parse(text, "gm.toml", casefile::case_schema());
  return build_structure(read_structure_spec(doc.root(), dir));
}

fs::path records_dir() {
  const fs::path dir = fs::path(SEICHE_BINARY_DIR) / "test_ground_motion_input";
  fs::create_directories(dir);
  std::ofstream(dir / "rec.AT2") << "PEER NGA STRONG MOTION DATABASE RECORD\nTEST\n"
                                    "ACCELERATION TIME SERIES IN UNITS OF G\n"
                                    "NPTS=    4, DT=   .0100 SEC\n 0.1 0.2\n -0.1 0.3\n";
  std::ofstream(dir / "rec.csv") << "# constant offset\ntime,acc\n0,1\n1,1\n2,1\n";
  return dir;
}

}  // namespace

TEST(GroundMotionInput, At2RecordShiftedScaledAndPadded) {
  const StructureCase c = build(R"(
[[structure.ground_motion]]
file = "rec.AT2"
scale = 2.0
direction = [3.0, 0.0, 4.0]
start_time = 0.5
)",
                                records_dir());
  ASSERT_EQ(c.model.ground_motions.size(), 1u);
  const GroundMotion& g = c.model.ground_motions[0];
  EXPECT_NEAR((g.direction - Vec3(0.6, 0.0, 0.8)).norm(), 0.0, 1e-15);
  const double G = seismic::standard_gravity;
  EXPECT_DOUBLE_EQ(g.acceleration(0.5), 0.2 * G);          // first sample at start_time
  EXPECT_DOUBLE_EQ(g.acceleration(0.515), 0.5 * 0.2 * G);  // halfway to -0.1 g x 2
  EXPECT_DOUBLE_EQ(g.acceleration(0.53), 0.6 * G);         // last sample
  EXPECT_DOUBLE_EQ(g.acceleration(0.3), 0.0);              // at rest before ...
  EXPECT_DOUBLE_EQ(g.acceleration(0.49), 0.0);
  EXPECT_DOUBLE_EQ(g.acceleration(0.55), 0.0);  // ... and after (ramp over one interval)
  EXPECT_DOUBLE_EQ(g.acceleration(0.535), 0.3 * G);
}

// A constant offset record with baseline = "constant" becomes 0 (seismic/baseline.hpp).
TEST(GroundMotionInput, CsvRecordWithBaselineCorrection) {
  const StructureCase c = build(R"(
[[structure.ground_motion]]
file = "rec.csv"
units = "m/s^2"
time_column = "time"
column = "acc"
baseline = "constant"
)",
                                records_dir());
  for (double t : {0.0, 0.7, 2.0}) {
    EXPECT_NEAR(c.model.ground_motions[0].acceleration(t), 0.0, 1e-12);
  }
}

TEST(GroundMotionInput, NeedsATransientAnalysis) {
  for (const std::string type : {"static", "modal", "nonlinear_static"}) {
    try {
      build("[[structure.ground_motion]]\nfile = \"rec.AT2\"\n", records_dir(), type);
      FAIL() << type;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("needs a transient analysis"), std::string::npos);
    }
  }
  EXPECT_NO_THROW(build("[[structure.ground_motion]]\nfile = \"rec.AT2\"\n", records_dir(),
                        "nonlinear_transient"));
}
