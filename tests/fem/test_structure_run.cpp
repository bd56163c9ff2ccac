// Structure-only runs from case files (cases/structure_*), shortened where needed, and the
// Gmsh reader (physical groups, errors with line numbers).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/case_run.hpp"
#include "casefile/case_schema.hpp"
#include "config/document.hpp"
#include "core/error.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/structure_spec.hpp"

using namespace seiche;
namespace fs = std::filesystem;

namespace {

// Runs the example `name` into a folder of the test's own (ctest runs the tests side by side).
fs::path run_case(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const fs::path file = fs::path(SEICHE_SOURCE_DIR) / "cases" / name / "case.toml";
  const config::Document doc =
      config::Document::parse_file(file, casefile::case_schema(), overrides);
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path out = fs::path(SEICHE_BINARY_DIR) / "tests/fem/runs" / (name + "-" + test);
  fs::remove_all(out);
  EXPECT_NO_THROW(app::run_participants(doc, app::read_specs(doc), out));
  return out;
}

std::vector<std::vector<double>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

// The Scordelis-Lo example case: |uz| at the free-edge mid-side (the last node of the theta1
// probe set, at y = 25) = 0.3024 within 2% (MacNeal & Harder 1985), output files present.
TEST(StructureRun, ScordelisLoCase) {
  const fs::path out = run_case("structure_scordelis_lo");
  const auto rows = read_csv(out / "structure_nodes.csv");
  ASSERT_EQ(rows.size(), 1u);
  const double uz = rows[0].back();
  EXPECT_NEAR(std::abs(uz) / 0.3024, 1.0, 0.02);
  EXPECT_TRUE(fs::exists(out / "structure.pvd"));
  EXPECT_TRUE(fs::exists(out / "structure_000000.vtu"));
  // Reactions balance the self weight 90 * (25 * 25 * 40 deg in rad) in z, to 1e-6 (the
  // quadratic geometry differs from the exact cylinder by O(dtheta^4) ~ 1e-7 in area).
  const double fz = read_csv(out / "structure_reactions.csv").back()[3];  // total row
  EXPECT_NEAR(fz / (90.0 * 25 * 25 * 40 * M_PI / 180), 1.0, 1e-6);
}

// A linear static or modal analysis writes no checkpoints, also when the wall-clock schedule
// says one is due (the loop asks only participants that can continue from one).
TEST(StructureRun, OneShotAnalysesWriteNoCheckpoints) {
  for (const char* name : {"structure_scordelis_lo", "structure_plate_modes"}) {
    const fs::path out = run_case(name, {"checkpoint.wall_interval=1e-9"});
    EXPECT_TRUE(fs::exists(out / "structure_000000.vtu")) << name;
    EXPECT_FALSE(fs::exists(out / "checkpoints") && !fs::is_empty(out / "checkpoints")) << name;
  }
}

TEST(StructureRun, ModalCaseWritesAscendingFrequencies) {
  const fs::path out = run_case("structure_plate_modes", {"structure.analysis.modes=4"});
  const auto rows = read_csv(out / "structure_modes.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GT(rows[i][1], rows[i - 1][1]);
  EXPECT_TRUE(fs::exists(out / "structure_000003.vtu"));
}

// Shortened transient example: t = 0 row, one row per step, frames every 25 steps.
TEST(StructureRun, TransientCaseShortened) {
  const fs::path out = run_case("structure_plate_step", {"run.t_end=0.01"});
  const auto energy = read_csv(out / "structure_energy.csv");
  ASSERT_EQ(energy.size(), 51u);
  EXPECT_EQ(energy[0][0], 0.0);
  EXPECT_GT(energy.back()[2], 0.0);
  EXPECT_TRUE(fs::exists(out / "structure_000002.vtu"));
}

// A transient writes a frame at every multiple of [output] frame_interval and a CSV row at every
// multiple of csv_interval to [run] t_end (plate_step: dt = 0.2 ms, 50 steps; frames every 10
// steps, rows every 5). Reference: the times k * interval themselves (docs/conventions.md, the
// cadence as defined); tolerance 1e-12 s, 50 sums of dt rounded (50 eps * 0.01 s ~ 1e-16 s) with
// the 10 significant digits of the CSV (1e-12 s at 0.01 s).
TEST(StructureRun, TransientWritesAtItsIntervals) {
  const fs::path out =
      run_case("structure_plate_step",
               {"run.t_end=0.01", "output.frame_interval=0.002", "output.csv_interval=0.001"});
  for (const char* file : {"structure_energy.csv", "structure_nodes.csv"}) {
    const auto rows = read_csv(out / file);
    ASSERT_EQ(rows.size(), 11u) << file;
    for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_NEAR(rows[k][0], 1e-3 * k, 1e-12) << file;
  }
  std::ifstream pvd(out / "structure.pvd");
  const std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  std::vector<double> times;
  for (auto at = text.find("timestep=\""); at != std::string::npos;
       at = text.find("timestep=\"", at + 1)) {
    times.push_back(std::stod(text.substr(at + 10)));
  }
  ASSERT_EQ(times.size(), 6u);
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 2e-3 * k, 1e-12);
  EXPECT_TRUE(fs::exists(out / "structure_000005.vtu"));
  EXPECT_FALSE(fs::exists(out / "structure_000006.vtu"));
}

namespace {

// The message of the plate_step case read with `overrides` ("": none).
std::string transient_error(const std::vector<std::string>& overrides) {
  const fs::path file = fs::path(SEICHE_SOURCE_DIR) / "cases/structure_plate_step/case.toml";
  const config::Document doc =
      config::Document::parse_file(file, casefile::case_schema(), overrides);
  try {
    fem::read_structure_spec(doc.root(), file.parent_path());
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// An output interval of a transient that is not a whole multiple of dt (within 1e-9) is
// refused naming the key, its value, dt and the nearest valid intervals; a multiple up to
// rounding is taken.
TEST(StructureRun, TransientIntervalsMustBeMultiplesOfDt) {
  EXPECT_NE(transient_error({"output.frame_interval=0.0025"})
                .find("[output.frame_interval] 0.0025 s is not a whole multiple of "
                      "[structure.analysis] dt = 0.0002 s (a structural transient writes its "
                      "outputs every so many steps): use 0.0024 s or 0.0026 s"),
            std::string::npos);
  EXPECT_NE(transient_error({"output.csv_interval=1.0e-4"})
                .find("[output.csv_interval] 0.0001 s is not a whole multiple of "
                      "[structure.analysis] dt = 0.0002 s (a structural transient writes its "
                      "outputs every so many steps): use 0.0002 s"),
            std::string::npos);
  EXPECT_EQ(transient_error({"output.frame_interval=0.0060000000001"}), "");
}

// The keys a transient took its end and frames from are refused naming the keys that replace
// them; a nonlinear static path keeps them.
TEST(StructureRun, TransientRefusesThePathKeys) {
  EXPECT_NE(transient_error({"structure.analysis.end_time=0.05"})
                .find("[structure.analysis.end_time] structure.analysis.end_time is now [run] "
                      "t_end for transient analyses: set t_end = 0.05 in [run]"),
            std::string::npos);
  EXPECT_NE(transient_error({"structure.analysis.output_every=5"})
                .find("[structure.analysis.output_every] structure.analysis.output_every is now "
                      "[output] frame_interval for transient analyses: set frame_interval = "
                      "0.001 in [output] (5 steps of dt = 0.0002 s)"),
            std::string::npos);
  const fs::path file = fs::path(SEICHE_SOURCE_DIR) / "cases/structure_plate_collapse/case.toml";
  const config::Document doc = config::Document::parse_file(
      file, casefile::case_schema(), {"structure.analysis.end_time=2.0", "run.t_end=5.0"});
  const fem::StructureSpec spec = fem::read_structure_spec(doc.root(), file.parent_path());
  EXPECT_EQ(spec.analysis.end_time, 2.0);
  EXPECT_EQ(spec.analysis.nonlinear.end_time, 2.0);
  EXPECT_EQ(spec.analysis.frame_every, 2);  // the case's output_every
}

// The nonlinear static example (elasto-plastic plate collapse, displacement control): one row
// per increment, the control column reaching control_value, and the pressure levelling off
// within 10% of the yield-line collapse pressure 24 M_p / a^2 = 150 kPa (issue 4; the unit test
// test_fem_nonlinear_static checks the plateau itself); plastic strain in the frames.
TEST(StructureRun, NonlinearPlateCollapseCase) {
  const fs::path out = run_case("structure_plate_collapse", {"structure.nonlinear.steps=10"});
  const auto rows = read_csv(out / "structure_load_displacement.csv");
  ASSERT_EQ(rows.size(), 11u);  // step 0 and 10 increments
  EXPECT_NEAR(rows.back()[4], -0.1, 1e-12);
  EXPECT_NEAR(rows.back()[2] * 1.0e3 / 150.0e3, 1.0, 0.10);
  EXPECT_GT(rows.back()[2], rows[5][2]);  // still rising slightly: perfectly plastic plateau
  // Equilibrium: the total row of structure_reactions.csv balances the pressure (the rows of
  // the two supported edges both count their shared corner node, which carries a downward
  // corner force).
  const double fz = read_csv(out / "structure_reactions.csv").back()[3];
  EXPECT_NEAR(fz / (rows.back()[2] * 1.0e3 * 0.25), 1.0, 1e-5);
  std::ifstream vtu(out / "structure_000005.vtu");  // the last frame (output_every = 2)
  const std::string text((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
  for (const char* name : {"equivalent_plastic_strain", "yielded_layers", "crack_state"}) {
    EXPECT_NE(text.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  }
}

// The transient example run as nonlinear_transient (linear elastic steel): the probe-node
// histories equal those of the linear Newmark run to 1e-6 of the largest deflection (Newton
// tolerance 1e-6 of the force scale), frames and the energy CSV with its work columns.
// Validation: the McNeice corner-supported reinforced-concrete slab (cases/structure_mcneice_slab,
// Jofriet & McNeice 1971) against the test's load-deflection curve, "within 15% over the cracking
// and yielding range". The experimental points: McNeice (1967) as plotted in the DIANA
// Verification Report "McNeice slab" (DIANA FEA BV), deflection of the gauge point on a centre
// line 76.2 mm from the centre, as digitised there (gauge deflection [mm], total load [kN]) in a
// public C# test suite (rumata-ap/OpenCS, CSfea.Tests/McNeiceSlabTests.cs, "DIANA curve,
// digitised 07.10.2026"); the case README
// gives the chain of sources and its caveats. The points from 0.75 mm (just past first cracking,
// about 3 kN in this model) to 5 mm (0.87 of the yield-line load 4 m_p = 12.4 kN; the first
// yielded layers appear by w_centre = 2.5 mm) are compared with the computed curve interpolated
// at their deflections. The run is shortened to w_centre = 5.5 mm (22 increments of the full
// case's 0.25 mm): about 5 s.
TEST(StructureRun, McNeiceSlabAgainstTheTest) {
  const std::vector<std::pair<double, double>> experiment = {
      {0.75, 4.70}, {1.00, 5.73}, {1.25, 6.35},  {1.50, 6.76},  {1.75, 7.08},  {2.00, 7.54},
      {2.25, 7.78}, {2.50, 8.34}, {2.75, 8.68},  {3.00, 9.03},  {3.25, 9.34},  {3.50, 9.52},
      {3.75, 9.70}, {4.00, 9.94}, {4.25, 10.18}, {4.50, 10.37}, {4.75, 10.57}, {5.00, 10.83}};
  const fs::path out =
      run_case("structure_mcneice_slab",
               {"structure.nonlinear.control_value=-0.0055", "structure.nonlinear.steps=22"});
  const auto path = read_csv(out / "structure_load_displacement.csv");
  const auto nodes = read_csv(out / "structure_nodes.csv");  // t, then u of gauge, centre
  ASSERT_EQ(path.size(), 23u);
  ASSERT_EQ(nodes.size(), path.size());
  ASSERT_EQ(nodes[0].size(), 7u);
  EXPECT_NEAR(nodes.back()[6], -0.0055, 1e-12);  // the centre is the control node
  // The corner reaction balances a quarter of the load (load factor x 1 kN) to 1e-6.
  EXPECT_NEAR(path.back()[7] / (path.back()[2] * 250.0), 1.0, 1e-6);
  std::vector<double> w, p;  // gauge deflection [mm], load [kN]
  for (std::size_t i = 0; i < path.size(); ++i) {
    w.push_back(-nodes[i][3] * 1e3);
    p.push_back(path[i][2]);
    if (i > 0) {
      ASSERT_GT(w[i], w[i - 1]);
    }
  }
  ASSERT_GT(w.back(), experiment.back().first);
  for (const auto& [we, pe] : experiment) {
    std::size_t k = 1;
    while (w[k] < we) ++k;
    const double pc = p[k - 1] + (p[k] - p[k - 1]) * (we - w[k - 1]) / (w[k] - w[k - 1]);
    EXPECT_NEAR(pc / pe, 1.0, 0.15) << "w = " << we << " mm: computed " << pc << " kN";
  }
}

// The plate-collapse case under load control with 200 kPa (1.33 x the yield-line pressure):
// Newton fails past the limit point; after max_cuts bisections the run throws NumericalError
// (exit 3) naming the increment and error_elements.vtu, which holds the elements around the
// worst DOF's node (1 to 4 shell9 cells) with the material state; the frames so far stay.
TEST(StructureRun, NonlinearFailureWritesTheOffendingElements) {
  const fs::path file = fs::path(SEICHE_SOURCE_DIR) / "cases/structure_plate_collapse/case.toml";
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("pressure = 1000.0"), 17, "pressure = 2.0e5");
  const config::Document doc = config::Document::parse(
      text, file.string(), casefile::case_schema(),
      {"structure.nonlinear.control=\"load\"", "structure.nonlinear.max_cuts=2",
       "structure.nonlinear.monitor=false"});
  const fs::path out = fs::path(SEICHE_BINARY_DIR) / "tests/fem/runs/plate_collapse_failure";
  fs::remove_all(out);
  try {
    app::run_participants(doc, app::read_specs(doc), out);
    ADD_FAILURE() << "a load beyond collapse converged";
  } catch (const core::NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Newton-Raphson failed in increment"), std::string::npos) << what;
    EXPECT_NE(what.find("error_elements.vtu"), std::string::npos) << what;
  }
  std::ifstream vtu(out / "error_elements.vtu");
  const std::string xml((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
  const auto at = xml.find("NumberOfCells=\"");
  ASSERT_NE(at, std::string::npos);
  const int cells = std::stoi(xml.substr(at + 15));
  EXPECT_GE(cells, 1);
  EXPECT_LE(cells, 4);
  EXPECT_NE(xml.find("Name=\"equivalent_plastic_strain\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "structure_000000.vtu"));
}

// structure_plate_step for 0.01 s as a nonlinear transient with `extra` settings, against the
// linear run: the largest difference of the probe displacements over the largest displacement;
// `out` the nonlinear run's folder.
double nonlinear_against_linear(const std::vector<std::string>& extra, fs::path& out) {
  const std::vector<std::string> shorter = {"run.t_end=0.01"};
  const auto reference = read_csv(run_case("structure_plate_step", shorter) / "structure_nodes.csv");
  std::vector<std::string> nl = shorter;
  nl.push_back("structure.analysis.type=\"nonlinear_transient\"");
  nl.insert(nl.end(), extra.begin(), extra.end());
  out = run_case("structure_plate_step", nl);
  const auto rows = read_csv(out / "structure_nodes.csv");
  EXPECT_EQ(rows.size(), reference.size());
  double scale = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < std::min(rows.size(), reference.size()); ++i) {
    for (std::size_t j = 1; j < rows[i].size(); ++j) {
      scale = std::max(scale, std::abs(reference[i][j]));
      worst = std::max(worst, std::abs(rows[i][j] - reference[i][j]));
    }
  }
  return worst / scale;
}

TEST(StructureRun, NonlinearTransientMatchesTheLinearRun) {
  fs::path out;
  EXPECT_LT(nonlinear_against_linear({}, out), 1e-6);
  const auto energy = read_csv(out / "structure_energy.csv");
  ASSERT_EQ(energy.size(), 51u);
  EXPECT_EQ(energy[0].size(), 10u);  // t, kinetic, internal and external work, reaction F and M
  EXPECT_TRUE(fs::exists(out / "structure_000002.vtu"));
}

// The same case through the case file with kinematics = "corotational" (large rotations in time,
// theory §15): at this amplitude (w / L ~ 5e-4, rotations ~1e-3 rad) it is the linear run up to
// the co-rotational terms of the order of the rotations (test_corotational_dynamics.cpp), so
// within 2e-3 of the largest displacement (measured 1.8e-4; alpha = 0 is stable at this
// amplitude, and warned); the energy file and frames as for small kinematics.
TEST(StructureRun, NonlinearTransientWithLargeRotationsCase) {
  fs::path out;
  const double relative =
      nonlinear_against_linear({"structure.nonlinear.kinematics=\"corotational\""}, out);
  std::printf("corotational case: largest difference %.2e of the largest displacement\n", relative);
  EXPECT_LT(relative, 2e-3);
  EXPECT_EQ(read_csv(out / "structure_energy.csv").size(), 51u);
  EXPECT_TRUE(fs::exists(out / "structure_000002.vtu"));
}

namespace {
// One 9-node quadrangle [0,1]^2 with a physical curve "clamped" (x = 0) and surface "plate".
const char* gmsh_plate = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
2
1 1 "clamped"
2 2 "plate"
$EndPhysicalNames
$Entities
0 1 1 0
4 0 0 0 0 1 0 1 1
1 0 0 0 1 1 0 1 2
$EndEntities
$Nodes
2 9 1 9
1 4 0 3
1
4
8
0 0 0
0 1 0
0 0.5 0
2 1 0 6
2
3
5
6
7
9
1 0 0
1 1 0
0.5 0 0
1 0.5 0
0.5 1 0
0.5 0.5 0
$EndNodes
$Elements
2 2 1 2
1 4 8 1
1 1 4 8
2 1 10 1
2 1 2 3 4 5 6 7 8 9
$EndElements
)";
}  // namespace

TEST(GmshReader, ReadsShellsAndPhysicalGroups) {
  fem::Mesh mesh;
  fem::read_gmsh_text(gmsh_plate, "plate.msh", 0.01, 0, mesh);
  ASSERT_EQ(mesh.elements(), 1);
  EXPECT_EQ(mesh.kind[0], fem::ElementKind::shell9);
  EXPECT_EQ(mesh.node_sets.at("clamped").size(), 3u);
  EXPECT_EQ(mesh.node_sets.at("plate").size(), 9u);
  EXPECT_EQ(mesh.element_sets.at("plate").size(), 1u);
}

TEST(GmshReader, BrokenFileNamesTheLine) {
  std::string broken = gmsh_plate;
  broken.replace(broken.find("0.5 1 0"), 7, "0.5 x 0");
  fem::Mesh mesh;
  try {
    fem::read_gmsh_text(broken, "plate.msh", 0.01, 0, mesh);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plate.msh:34:"), std::string::npos) << e.what();
  }
  mesh = {};
  std::string truncated(gmsh_plate);
  truncated.resize(truncated.find("$EndElements") - 2);
  EXPECT_THROW(fem::read_gmsh_text(truncated, "plate.msh", 0.01, 0, mesh), core::InputError);
}
