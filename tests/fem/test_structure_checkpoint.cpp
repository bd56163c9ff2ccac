// The structure's checkpoint group (fem/structure_checkpoint.hpp): a nonlinear transient's parts
// (Newmark state, the solver's own state, the committed material history and nodal rotations)
// and a nonlinear static path's read back bit for bit under any group name; the output record
// under outputs/; the refusals with today's messages (no nonlinear part, no static path, another
// DOF count, no structure group).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../io/temp_folder.hpp"
#include "core/error.hpp"
#include "fem/structure_checkpoint.hpp"
#include "io/checkpoint_file.hpp"

namespace fs = std::filesystem;
using namespace seiche;
using namespace seiche::fem;

namespace {

class StructureCheckpointFile : public test::TempFolder {};

Eigen::VectorXd values(int n, double scale) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * (i + 1) / 3.0;
  return v;
}

DynamicCheckpoint dynamic() {
  return {.state = {.u = values(12, 1e-3),
                    .v = values(12, -0.1),
                    .a = values(12, 7.0),
                    .t = 0.0125,
                    .f = values(10, 2.5)},
          .step = 25,
          .substep_level = 3,
          .substep_phase = 384};
}

StructureResponse::Snapshot response() {
  StructureResponse::Snapshot s;
  s.history = {0.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e-3};
  Mat3 R;
  R << 0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0;  // not symmetric: the order matters
  s.rotations = {Mat3::Identity(), R / 3.0};
  return s;
}

// The committed history (signed zeros included) and the nodal rotations, read back exactly.
void expect_same_response(const StructureResponse::Snapshot& written,
                          const StructureResponse::Snapshot& read) {
  ASSERT_EQ(read.history.size(), written.history.size());
  for (std::size_t i = 0; i < written.history.size(); ++i) {
    EXPECT_EQ(read.history[i], written.history[i]) << i;
    EXPECT_EQ(std::signbit(read.history[i]), std::signbit(written.history[i])) << i;
  }
  ASSERT_EQ(read.rotations.size(), written.rotations.size());
  for (std::size_t i = 0; i < written.rotations.size(); ++i) {
    EXPECT_TRUE(read.rotations[i] == written.rotations[i]) << "rotation " << i;
  }
}

}  // namespace

TEST_F(StructureCheckpointFile, NonlinearTransientRoundTripIsExact) {
  const DynamicCheckpoint d = dynamic();
  NonlinearTransientCheckpoint n;
  n.solver = {.f_int = values(12, 1e5),
              .internal_work = 1.0 / 7.0,
              .external_work = 2.5,
              .steps = 25,
              .tangent_solver = LinearSolver::Type::umfpack};
  n.response = response();
  {
    io::CheckpointWriter w(dir_ / "c.h5");
    write_dynamic(w, "structure/", d);
    write_nonlinear_transient(w, "structure/", n);
    w.commit();
  }
  const io::CheckpointReader r(dir_ / "c.h5");
  const DynamicCheckpoint e = read_dynamic(r, "structure/");
  EXPECT_TRUE(e.state.u == d.state.u && e.state.v == d.state.v && e.state.a == d.state.a &&
              e.state.f == d.state.f);
  EXPECT_EQ(e.state.t, d.state.t);
  EXPECT_EQ(e.step, d.step);
  EXPECT_EQ(e.substep_level, 3);
  EXPECT_EQ(e.substep_phase, 384);
  const NonlinearTransientCheckpoint m = read_nonlinear_transient(r, "structure/");
  EXPECT_TRUE(m.solver.f_int == n.solver.f_int);
  EXPECT_EQ(m.solver.internal_work, n.solver.internal_work);
  EXPECT_EQ(m.solver.external_work, n.solver.external_work);
  EXPECT_EQ(m.solver.steps, n.solver.steps);
  EXPECT_EQ(m.solver.tangent_solver, LinearSolver::Type::umfpack);
  expect_same_response(n.response, m.response);
  // the dataset names of the earlier whole-run checkpoints
  for (const char* name : {"structure/u", "structure/f", "structure/time", "structure/step",
                           "structure/nonlinear/f_int", "structure/nonlinear/rotations"}) {
    EXPECT_TRUE(r.has(name)) << name;
  }
}

TEST_F(StructureCheckpointFile, StaticPathRoundTripIsExact) {
  StaticPathCheckpoint p;
  p.state = {.u = values(12, 1e-3),
             .time = 0.0,
             .load_factor = 146.25,
             .step = 25,
             .nominal = 1.0 / 3.0,
             .size = -2.5e-3,
             .previous = values(10, -1e-4),
             .tangent_solver = LinearSolver::Type::umfpack};
  p.response = response();
  p.reactions = values(12, 1e3);
  {
    io::CheckpointWriter w(dir_ / "c.h5");
    write_static_path(w, "part/", p);
    w.commit();
  }
  const io::CheckpointReader r(dir_ / "c.h5");
  const StaticPathCheckpoint q = read_static_path(r, "part/", p.state.u);
  EXPECT_TRUE(q.state.u == p.state.u && q.state.previous == p.state.previous);
  EXPECT_EQ(q.state.time, p.state.time);
  EXPECT_EQ(q.state.load_factor, p.state.load_factor);
  EXPECT_EQ(q.state.step, p.state.step);
  EXPECT_EQ(q.state.nominal, p.state.nominal);
  EXPECT_EQ(q.state.size, p.state.size);
  EXPECT_EQ(q.state.tangent_solver, LinearSolver::Type::umfpack);
  expect_same_response(p.response, q.response);
  EXPECT_TRUE(q.reactions == p.reactions);
  EXPECT_TRUE(r.has("part/static/load_factor"));
}

TEST_F(StructureCheckpointFile, OutputRecordUnderTheGroup) {
  const run::OutputRecord record{
      .frame_times = {0.0, 0.005, 0.01},
      .csv_rows = {{"structure_energy.csv", 26}, {"structure_nodes.csv", 26}}};
  {
    io::CheckpointWriter w(dir_ / "c.h5");
    write_output_record(w, "structure/", record);
    w.commit();
  }
  const io::CheckpointReader r(dir_ / "c.h5");
  const run::OutputRecord back = read_output_record(r, "structure/");
  EXPECT_EQ(back.frame_times, record.frame_times);
  EXPECT_EQ(back.csv_rows, record.csv_rows);
  EXPECT_TRUE(r.has("structure/outputs/frame_times"));
}

// A linear transient's group: no nonlinear part, no static path, each refused naming what the
// checkpoint was written by; a group of another DOF count and a missing group too.
TEST_F(StructureCheckpointFile, GroupsThatDoNotFitAreRefused) {
  {
    io::CheckpointWriter w(dir_ / "c.h5");
    write_dynamic(w, "structure/", dynamic());
    w.commit();
  }
  const io::CheckpointReader r(dir_ / "c.h5");
  const auto message = [](auto&& read) {
    try {
      read();
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message([&] {
              read_nonlinear_transient(r, "structure/");
            }).find("holds no material history (written by a linear transient run)"),
            std::string::npos);
  EXPECT_NE(message([&] {
              read_static_path(r, "structure/", {});
            }).find("holds no nonlinear static path"),
            std::string::npos);
  EXPECT_NE(message([&] { read_dynamic(r, "fluid/"); }).find("holds no structure state"),
            std::string::npos);
  DofMap dofs;
  dofs.total = 18;
  EXPECT_NE(message([&] {
              check_fits(dofs, dynamic().state);
            }).find("12 structural DOFs where the case has 18"),
            std::string::npos);
}
