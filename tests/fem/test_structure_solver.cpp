// fem::StructureSolver, the structure as a participant of the one time loop
// (fem/structure_solver.hpp), on the yielding plate of tests/integration/nonlinear_restart (a
// quarter of a simply supported steel plate, 4 x 4 shell9, under a sudden pressure):
// - save() at step k, m more steps, restore(), the same m steps again: the whole state (every
//   dataset of its checkpoint group but the output record) bitwise the same as the first time,
//   for the linear and the nonlinear transient and the static path (load and displacement
//   control, arc length);
// - an external nodal load f_x(t) equals the same load given as a model nodal load, bitwise
//   (the vectors are added in the same order: the model's loads, then f_x): constant in a
//   linear HHT transient, a nonlinear transient and a static path under load control, and
//   time-varying in a nonlinear Newmark whose steps bisect (each substep sees it at its time);
// - the one-shot analyses, the analysis type's name table, and the refusals (a modal analysis
//   takes no external load; the path-following controls neither; a checkpoint group without its
//   output record).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "../io/temp_folder.hpp"
#include "casefile/case_schema.hpp"
#include "config/document.hpp"
#include "core/error.hpp"
#include "fem/analysis_type.hpp"
#include "fem/case_builder.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/structure_checkpoint.hpp"
#include "fem/structure_solver.hpp"
#include "fem_test_util.hpp"
#include "io/checkpoint_file.hpp"

namespace fs = std::filesystem;
using namespace seiche;
using namespace seiche::fem;

namespace {

// The plate, 40 steps of dt to [run] t_end with a frame every 5 and a row every step;
// `extra`: more TOML (overrides are given as --set strings).
const char* plate_case = R"(
[run]
t_end = 0.02
[output]
frame_interval = 2.5e-3
csv_interval = 5.0e-4
[structure]
thickness_points = 5
[structure.materials.steel]
type = "j2_plasticity"
E = 2.0e11
nu = 0.3
rho = 7850.0
fy = 2.5e8
[structure.mesh]
type = "rectangle"
element = "shell9"
lx = 0.5
ly = 0.5
nx = 4
ny = 4
thickness = 0.01
material = "steel"
[[structure.node_sets]]
name = "centre"
points = [[0.5, 0.5, 0.0]]
[[structure.supports]]
set = "xmin"
type = "dofs"
dofs = "uz"
[[structure.supports]]
set = "ymin"
type = "dofs"
dofs = "uz"
[[structure.supports]]
set = "xmax"
type = "symmetry_x"
[[structure.supports]]
set = "ymax"
type = "symmetry_y"
[[structure.loads]]
type = "pressure"
set = "top"
pressure = 1.2e5
[structure.analysis]
dt = 5.0e-4
elastic_materials = true
[structure.damping]
mass = 5.0
[structure.nonlinear]
monitor = false
)";

StructureCase plate(const std::vector<std::string>& overrides, const std::string& extra = "") {
  const config::Document doc = config::Document::parse(
      std::string(plate_case) + extra, "plate.toml", casefile::case_schema(), overrides);
  return build_structure(read_structure_spec(doc.root(), "."));
}

const std::vector<std::string> linear = {"structure.analysis.type=\"transient\""};
const std::vector<std::string> nonlinear = {"structure.analysis.type=\"nonlinear_transient\""};
// A static path with its own pseudo-time end and frame cadence, and the path control `control`.
std::vector<std::string> static_path(std::vector<std::string> control) {
  control.insert(control.begin(),
                 {"structure.analysis.type=\"nonlinear_static\"",
                  "structure.analysis.end_time=0.02", "structure.analysis.output_every=5"});
  return control;
}
const std::vector<std::string> load_path =
    static_path({"structure.nonlinear.control=\"load\"", "structure.nonlinear.steps=8"});
const std::vector<std::string> displacement_path = static_path(
    {"structure.nonlinear.control=\"displacement\"", "structure.nonlinear.control_set=\"centre\"",
     "structure.nonlinear.control_value=-0.02", "structure.nonlinear.steps=8"});
const std::vector<std::string> arc_path =
    static_path({"structure.nonlinear.control=\"arc_length\"",
                 "structure.nonlinear.max_load_factor=1.0e3", "structure.nonlinear.max_steps=10",
                 "structure.nonlinear.desired_iterations=3", "structure.nonlinear.steps=8"});

// The datasets of a structure group and their types (true: int64).
const std::vector<std::pair<std::string, bool>> state_datasets = {
    {"u", false},
    {"v", false},
    {"a", false},
    {"f", false},
    {"time", false},
    {"step", true},
    {"nonlinear/f_int", false},
    {"nonlinear/internal_work", false},
    {"nonlinear/external_work", false},
    {"nonlinear/steps", true},
    {"nonlinear/tangent_solver", true},
    {"nonlinear/history", false},
    {"nonlinear/rotations", false},
    {"static/time", false},
    {"static/load_factor", false},
    {"static/step", true},
    {"static/nominal", false},
    {"static/size", false},
    {"static/previous", false},
    {"static/tangent_solver", true},
    {"static/reactions", false},
    {"static/history", false},
    {"static/rotations", false}};

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Every state dataset of group `a` bitwise equal to group `b`'s (and present in both or none);
// returns how many were compared.
int expect_same_groups(const fs::path& file, const std::string& a, const std::string& b) {
  const io::CheckpointReader r(file);
  int compared = 0;
  for (const auto& [name, integer] : state_datasets) {
    EXPECT_EQ(r.has(a + name), r.has(b + name)) << name;
    if (!r.has(a + name)) continue;
    const bool same = integer ? same_bits(r.int64s(a + name), r.int64s(b + name))
                              : same_bits(r.doubles(a + name), r.doubles(b + name));
    EXPECT_TRUE(same) << name << " differs between " << a << " and " << b;
    ++compared;
  }
  return compared;
}

class StructureSolverTest : public seiche::test::TempFolder {
 protected:
  // Starts a run of `structure_case` into dir_/`name` and advances it `steps` times.
  std::unique_ptr<StructureSolver> started(StructureCase structure_case, const std::string& name,
                                           int steps, NodalLoadFunction load = {}) {
    auto s = std::make_unique<StructureSolver>(std::move(structure_case), dir_ / name);
    fs::create_directories(dir_ / name);
    if (load) s->set_external_load(std::move(load));
    s->start();
    advance(*s, steps);
    return s;
  }

  static void advance(StructureSolver& s, int steps) {
    for (int k = 0; k < steps && !s.finished(); ++k) {
      s.advance(s.end_time());
      s.write_outputs(false);
    }
  }

  // save() after k steps, m steps, restore(), m steps again: both states bitwise the same.
  void expect_restore_repeats(const std::vector<std::string>& overrides, int k, int m) {
    auto s = started(plate(overrides), "run", k);
    const long step = s->step_count();
    const double time = s->time();
    const std::unique_ptr<run::SavedState> saved = s->save();
    advance(*s, m);
    ASSERT_EQ(s->step_count(), step + m);
    io::CheckpointWriter w(dir_ / "states.h5");
    s->write_checkpoint(w, "first/");
    s->restore(*saved);
    EXPECT_EQ(s->step_count(), step);
    EXPECT_EQ(s->time(), time);
    advance(*s, m);
    s->write_checkpoint(w, "second/");
    w.commit();
    EXPECT_GE(expect_same_groups(dir_ / "states.h5", "first/", "second/"), 6);
  }

  // The run of `overrides` with the external load `f_x` (and without the model load) and the
  // run with the model load `model_load` (TOML), `steps` steps: bitwise the same state.
  void expect_external_equals_model_load(const std::vector<std::string>& overrides,
                                         const std::string& model_load,
                                         const NodalLoadFunction& f_x, int steps) {
    auto with_model = started(plate(overrides, model_load), "model", steps);
    auto with_external = started(plate(overrides), "external", steps, f_x);
    ASSERT_EQ(with_model->step_count(), with_external->step_count());
    io::CheckpointWriter w(dir_ / "states.h5");
    with_model->write_checkpoint(w, "model/");
    with_external->write_checkpoint(w, "external/");
    w.commit();
    EXPECT_GE(expect_same_groups(dir_ / "states.h5", "model/", "external/"), 6);
  }
};

// The uz DOF of the plate's centre node (as StructureSolver numbers the DOFs).
int centre_uz(const StructureCase& c) {
  const DofMap dofs = number_dofs(c.model);
  return dofs.first[c.model.mesh.node_sets.at("centre").front()] + 2;
}

const char* centre_force = R"(
[[structure.loads]]
type = "nodal_force"
set = "centre"
force = [0.0, 0.0, -2.0e3]
)";

// -2 kN on the centre's uz, constant.
NodalLoadFunction constant_centre_force(const StructureCase& c) {
  const int dof = centre_uz(c);
  const int n = number_dofs(c.model).total;
  return [dof, n](double) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
    f[dof] = -2.0e3;
    return f;
  };
}

}  // namespace

TEST_F(StructureSolverTest, RestoreRepeatsTheLinearTransient) {
  expect_restore_repeats(linear, 7, 9);
}

TEST_F(StructureSolverTest, RestoreRepeatsTheNonlinearTransient) {
  expect_restore_repeats(nonlinear, 4, 5);
  // HHT alpha (f_int of the last step in the residual) with lumped mass
  std::vector<std::string> hht = nonlinear;
  hht.insert(hht.end(), {"structure.analysis.alpha=-0.1", "structure.analysis.lumped_mass=true"});
  expect_restore_repeats(hht, 3, 4);
}

TEST_F(StructureSolverTest, RestoreRepeatsTheStaticPath) {
  expect_restore_repeats(load_path, 2, 3);
  expect_restore_repeats(displacement_path, 2, 3);
  expect_restore_repeats(arc_path, 2, 3);
}

// Participant bookkeeping of a Newmark analysis: a fixed step, finished by the step count
// ceil(t_end / dt - 1e-9) (40 here), one step per advance() whatever the target.
TEST_F(StructureSolverTest, NewmarkStepsAreFixedAndCounted) {
  auto s = started(plate(linear), "run", 0);
  EXPECT_EQ(s->name(), "structure");
  EXPECT_EQ(s->analysis_type(), AnalysisType::linear_transient);
  EXPECT_TRUE(s->restartable());
  EXPECT_EQ(s->max_step(), 5.0e-4);
  EXPECT_EQ(s->advance(1.0).dt, 5.0e-4);
  EXPECT_EQ(s->step_count(), 1);
  s->write_outputs(false);
  advance(*s, 100);
  EXPECT_TRUE(s->finished());
  EXPECT_EQ(s->step_count(), 40);
  s->finish();
  EXPECT_TRUE(fs::exists(dir_ / "run/structure_energy.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "run/structure_000008.vtu"));  // frames at 0, 5, ..., 40
}

namespace {

// Sub-steps (a coupling's reduced step): whole steps of dt taken as two sub-steps of dt / 2 give
// the state of steps of dt / 2 — the same arithmetic (the effective matrix of dt / 2, the
// same updates), so equal to rounding; the plate has no prescribed motion, whose central
// differences use dt. The step counts and the rows come at whole steps only.
void expect_half_steps_equal_half_dt(const std::vector<std::string>& overrides,
                                     const std::filesystem::path& dir) {
  StructureSolver divided(plate(overrides), dir / "divided");
  std::vector<std::string> half = overrides;
  half.insert(half.end(), {"structure.analysis.dt=2.5e-4"});
  StructureSolver shorter(plate(half), dir / "shorter");
  for (StructureSolver* s : {&divided, &shorter}) {
    fs::create_directories(dir / (s == &divided ? "divided" : "shorter"));
    s->start();
  }
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(divided.set_substep_level(1), 1);
    EXPECT_EQ(divided.advance(1.0).dt, 2.5e-4);
    EXPECT_EQ(divided.step_count(), (k + 1) / 2);
    EXPECT_EQ(divided.at_whole_step(), k % 2 == 1);
    divided.write_outputs(false);
    shorter.advance(1.0);
    shorter.write_outputs(false);
  }
  const Eigen::VectorXd &a = divided.dynamic_state()->u, &b = shorter.dynamic_state()->u;
  EXPECT_NEAR(divided.time(), shorter.time(), 1e-15);
  EXPECT_GT(a.norm(), 1e-4);
  EXPECT_LE((a - b).norm(), 1e-12 * a.norm());
  EXPECT_LE((divided.dynamic_state()->v - shorter.dynamic_state()->v).norm(),
            1e-10 * shorter.dynamic_state()->v.norm());
  divided.finish();
  shorter.finish();
  // rows every csv_interval = 5e-4 s: the same times in both (dt / 2 writes every other step)
  const auto rows_of = [](const fs::path& f) {
    std::ifstream in(f);
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.find(',')));
    return rows;
  };
  EXPECT_EQ(rows_of(dir / "divided/structure_energy.csv"),
            rows_of(dir / "shorter/structure_energy.csv"));
  EXPECT_EQ(rows_of(dir / "divided/structure_energy.csv").size(), 12u);  // header, t = 0..5e-3
}

}  // namespace

TEST_F(StructureSolverTest, SubStepsOfTheLinearTransientAreShorterSteps) {
  expect_half_steps_equal_half_dt({"structure.analysis.type=\"transient\"", "run.t_end=0.005"},
                                  dir_ / "linear");
}

TEST_F(StructureSolverTest, SubStepsOfTheNonlinearTransientAreShorterSteps) {
  expect_half_steps_equal_half_dt(
      {"structure.analysis.type=\"nonlinear_transient\"", "run.t_end=0.005"}, dir_ / "nonlinear");
}

// The level of the next sub-step aligns with what the current step has taken (a longer one only
// where the sub-steps so far end on one of its ends), and save()/restore() carry it.
TEST_F(StructureSolverTest, SubStepLevelsAlignWithinTheStep) {
  auto s = started(plate(linear), "run", 0);
  EXPECT_EQ(s->set_substep_level(2), 2);
  s->advance(1.0);  // a quarter
  EXPECT_EQ(s->set_substep_level(1), 2) << "a half from a quarter would pass the step's end";
  s->advance(1.0);  // a half
  const std::unique_ptr<run::SavedState> half = s->save();
  EXPECT_EQ(s->set_substep_level(0), 1);
  EXPECT_EQ(s->advance(1.0).dt, 2.5e-4);
  EXPECT_TRUE(s->at_whole_step());
  EXPECT_EQ(s->step_count(), 1);
  EXPECT_NEAR(s->time(), 5.0e-4, 1e-18);
  EXPECT_EQ(s->set_substep_level(0), 0);
  EXPECT_EQ(s->set_substep_level(99), max_substep_level);
  s->restore(*half);
  EXPECT_EQ(s->substep_level(), 2);
  EXPECT_FALSE(s->at_whole_step());
  EXPECT_EQ(s->step_count(), 0);
}

// The static start of a nonlinear transient (small kinematics, elastic materials) is the linear
// one's static solution K u = f (to Newton's tolerance, 1e-6 of the force scale per increment),
// at rest; the next steps stay there (no step load: the kinetic energy of the steps that follow
// stays at round-off of what the sudden pressure puts in from rest, 1e-8 of it).
TEST_F(StructureSolverTest, NonlinearStaticStartIsTheStaticSolution) {
  std::vector<std::string> elastic = nonlinear;
  elastic.push_back("structure.materials.steel.fy=1.0e12");  // J2 that never yields
  StructureSolver lin(plate(linear), dir_ / "linear");
  StructureSolver nl(plate(elastic), dir_ / "nonlinear");
  StructureSolver rest(plate(elastic), dir_ / "rest");
  for (StructureSolver* s : {&lin, &nl, &rest}) {
    if (s != &rest) s->set_static_start();
  }
  fs::create_directories(dir_ / "linear");
  fs::create_directories(dir_ / "nonlinear");
  fs::create_directories(dir_ / "rest");
  lin.start();
  nl.start();
  rest.start();
  const Eigen::VectorXd &u_lin = lin.dynamic_state()->u, &u_nl = nl.dynamic_state()->u;
  EXPECT_GT(u_lin.norm(), 1e-3);
  EXPECT_LE((u_nl - u_lin).norm(), 1e-5 * u_lin.norm());
  EXPECT_EQ(nl.dynamic_state()->v.norm(), 0.0);
  const auto kinetic = [](const StructureSolver& s) { return s.dynamic_state()->v.squaredNorm(); };
  double from_rest = 0.0, from_static = 0.0;
  for (int k = 0; k < 5; ++k) {
    nl.advance(1.0);
    rest.advance(1.0);
    from_static = std::max(from_static, kinetic(nl));
    from_rest = std::max(from_rest, kinetic(rest));
  }
  EXPECT_GT(from_rest, 0.0);
  EXPECT_LE(from_static, 1e-8 * from_rest);
}

TEST_F(StructureSolverTest, ConstantExternalLoadIsAModelNodalLoad) {
  std::vector<std::string> hht = linear;
  hht.push_back("structure.analysis.alpha=-0.1");
  const NodalLoadFunction f_x = constant_centre_force(plate(linear));
  expect_external_equals_model_load(hht, centre_force, f_x, 12);
  expect_external_equals_model_load(nonlinear, centre_force, f_x, 6);
  // the static path ramps the model's loads without a history: a constant history keeps it at 1
  const std::string held = std::string(centre_force) + "history = [[0.0, 1.0], [1.0, 1.0]]\n";
  expect_external_equals_model_load(load_path, held, f_x, 4);
}

TEST_F(StructureSolverTest, PathFollowingAndModalRefuseAnExternalLoad) {
  StructureSolver arc(plate(arc_path), dir_);
  EXPECT_THROW(arc.set_external_load(constant_centre_force(plate(arc_path))), core::InputError);
  StructureSolver modal(plate({"structure.analysis.type=\"modal\""}), dir_);
  EXPECT_THROW(modal.set_external_load(constant_centre_force(plate(arc_path))), core::InputError);
  EXPECT_NO_THROW(modal.set_external_load({}));
}

// A time-varying external load (a ramp to 4 kN at the centre over 10 ms) and the same ramp as a
// model nodal load with that history, in a nonlinear Newmark that may take 4 Newton iterations
// per (sub)step: its yielding steps (from the 5th) bisect, and every substep sees f_x at its own
// time (the history is read through the same TimeFunction, so the products are bitwise the same).
TEST(ExternalLoads, TimeVaryingLoadThroughBisections) {
  fem::test::Plate with_model = fem::test::ss_plate(ElementKind::shell9);
  with_model.m.pressure_loads[0].pressure = 1.2e5;
  fem::test::Plate with_external = with_model;
  const TimeFunction ramp{.t = {0.0, 0.01}, .f = {0.0, 1.0}};
  const int centre = fem::test::nearest_node(with_model.m.mesh, Vec3(0.5, 0.5, 0.0));
  fem::test::point_load(with_model.m, centre, Vec3(0.0, 0.0, -4.0e3));
  with_model.m.nodal_loads.back().history = ramp;
  const DofMap dofs = number_dofs(with_model.m);
  const Assembler a_model(with_model.m, dofs), a_external(with_external.m, dofs);
  NewtonOptions newton{.max_iterations = 4, .max_cuts = 6};
  newton.monitor = false;
  const NewmarkOptions nm{.dt = 1e-3, .alpha = -0.05, .rayleigh_mass = 5.0};
  StructureResponse r_model(a_model), r_external(a_external);
  NonlinearNewmark model(r_model, nm, newton, LinearSolver::Type::cholmod);
  NonlinearNewmark external(r_external, nm, newton, LinearSolver::Type::cholmod);
  const int dof = dofs.first[centre] + 2;
  external.set_external_load([&](double t) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.total);
    f[dof] = ramp(t) * -4.0e3;
    return f;
  });
  DynamicState s_model = model.initial_state(), s_external = external.initial_state();
  int substeps = 0;
  for (int k = 0; k < 7; ++k) {
    substeps += model.step(s_model).substeps - 1;
    external.step(s_external);
    ASSERT_TRUE(s_model.u == s_external.u && s_model.v == s_external.v && s_model.a == s_external.a)
        << "step " << k + 1;
  }
  EXPECT_GT(substeps, 0) << "no step bisected: the test does not reach the substeps";
  EXPECT_EQ(model.internal_work(), external.internal_work());
  EXPECT_EQ(model.external_work(), external.external_work());
}

// The one-shot analyses: advance() solves, finished() after, no checkpoints.
TEST_F(StructureSolverTest, OneShotAnalysesSolveOnce) {
  for (const char* type : {"static", "modal"}) {
    const fs::path out = dir_ / type;
    fs::create_directories(out);
    StructureSolver s(plate({std::string("structure.analysis.type=\"") + type + "\"",
                             "structure.analysis.modes=3"}),
                      out);
    EXPECT_FALSE(s.restartable());
    EXPECT_EQ(s.max_step(), run::no_step_limit);
    s.start();
    EXPECT_FALSE(s.finished());
    s.advance(s.end_time());
    EXPECT_TRUE(s.finished());
    s.write_outputs(false);
    s.finish();
    EXPECT_TRUE(fs::exists(out / "structure_000000.vtu")) << type;
    EXPECT_TRUE(fs::exists(
        out / (std::string(type) == "modal" ? "structure_modes.csv" : "structure_reactions.csv")));
  }
}

// A checkpoint group without its own output record (formats 1 to 3 kept one for the whole run)
// is refused before any output is touched.
TEST_F(StructureSolverTest, GroupWithoutOutputRecordIsRefused) {
  auto s = started(plate(linear), "run", 2);
  {
    io::CheckpointWriter w(dir_ / "old.h5");
    write_dynamic(w, "structure/",
                  {.state = {.u = Eigen::VectorXd::Zero(s->dof_count()),
                             .v = Eigen::VectorXd::Zero(s->dof_count()),
                             .a = Eigen::VectorXd::Zero(s->dof_count()),
                             .t = 0.0,
                             .f = {}},
                   .step = 0});
    w.commit();
  }
  StructureSolver again(plate(linear), dir_ / "again");
  const io::CheckpointReader r(dir_ / "old.h5");
  try {
    again.read_checkpoint(r, "structure/");
    FAIL() << "read";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no record of the structure's outputs"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "again/structure_energy.csv"));
}

// One table maps the names of the case file to the enum and back; another name lists them.
TEST(AnalysisTypeNames, MapBothWays) {
  for (const AnalysisTypeInfo& i : analysis_types) {
    EXPECT_EQ(parse_analysis_type(i.name), i.type);
    EXPECT_EQ(name(i.type), i.name);
  }
  EXPECT_EQ(analysis_type_names().size(), analysis_types.size());
  try {
    parse_analysis_type("dynamic");
    FAIL() << "parsed";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nonlinear_transient"), std::string::npos) << e.what();
  }
}
