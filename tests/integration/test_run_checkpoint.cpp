// The structure part of a run's checkpoint (app/run_checkpoint.hpp): a nonlinear transient's
// snapshot (Newmark state, the solver's own state, the committed material history and nodal
// rotations) and a nonlinear static path's read back bit for bit; a linear transient's has no
// nonlinear part; a file of the
// earlier format 1 (fluid and linear transient runs) still reads; an unknown format is refused
// naming the ones this seiche reads.
#include <gtest/gtest.h>

#include <limits>

#include "../io/temp_folder.hpp"
#include "app/run_checkpoint.hpp"
#include "core/error.hpp"
#include "io/checkpoint_file.hpp"

namespace fs = std::filesystem;
using namespace seiche;

namespace {

class RunCheckpointFile : public test::TempFolder {};

Eigen::VectorXd values(int n, double scale) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * (i + 1) / 3.0;
  return v;
}

app::RunCheckpoint structure_checkpoint(bool nonlinear) {
  app::StructureSnapshot s{.state = {.u = values(12, 1e-3),
                                     .v = values(12, -0.1),
                                     .a = values(12, 7.0),
                                     .t = 0.0125,
                                     .f = {}},
                           .step = 25};
  if (nonlinear) {
    app::NonlinearStructureSnapshot n;
    n.solver = {.f_int = values(12, 1e5),
                .internal_work = 1.0 / 7.0,
                .external_work = 2.5,
                .steps = 25,
                .tangent_solver = fem::LinearSolver::Type::umfpack};
    n.response.history = {0.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e-3};
    Mat3 R;
    R << 0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0;  // not symmetric: the order matters
    n.response.rotations = {Mat3::Identity(), R / 3.0};
    s.nonlinear = n;
  }
  app::RunCheckpoint c{.structure = s, .resolved_case = "[structure]\n"};
  c.counters.frame_times = {0.0, 0.005, 0.01};
  c.counters.csv_rows = {{"structure_energy.csv", 26}, {"structure_nodes.csv", 26}};
  return c;
}

// The committed history (signed zeros included) and the nodal rotations, read back exactly.
void expect_same_response(const fem::StructureResponse::Snapshot& written,
                          const fem::StructureResponse::Snapshot& read) {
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

// Reference: the values written, exactly.
TEST_F(RunCheckpointFile, NonlinearStructureRoundTripIsExact) {
  const app::RunCheckpoint c = structure_checkpoint(true);
  app::write_checkpoint(dir_ / "c.h5", c);
  const app::RunCheckpoint r = app::read_checkpoint(dir_ / "c.h5");
  ASSERT_TRUE(r.structure && r.structure->nonlinear);
  const app::StructureSnapshot &a = *c.structure, &b = *r.structure;
  EXPECT_TRUE(b.state.u == a.state.u && b.state.v == a.state.v && b.state.a == a.state.a);
  EXPECT_EQ(b.state.t, a.state.t);
  EXPECT_EQ(b.step, a.step);
  const app::NonlinearStructureSnapshot &na = *a.nonlinear, &nb = *b.nonlinear;
  EXPECT_TRUE(nb.solver.f_int == na.solver.f_int);
  EXPECT_EQ(nb.solver.internal_work, na.solver.internal_work);
  EXPECT_EQ(nb.solver.external_work, na.solver.external_work);
  EXPECT_EQ(nb.solver.steps, na.solver.steps);
  EXPECT_EQ(nb.solver.tangent_solver, fem::LinearSolver::Type::umfpack);
  expect_same_response(na.response, nb.response);
  EXPECT_EQ(r.counters.csv_rows, c.counters.csv_rows);
  EXPECT_EQ(r.counters.frame_times, c.counters.frame_times);
}

TEST_F(RunCheckpointFile, StaticPathRoundTripIsExact) {
  app::RunCheckpoint c = structure_checkpoint(false);
  app::StaticPathSnapshot p;
  p.state = {.u = c.structure->state.u,
             .time = 0.0,
             .load_factor = 146.25,
             .step = 25,
             .nominal = 1.0 / 3.0,
             .size = -2.5e-3,
             .previous = values(10, -1e-4),
             .tangent_solver = fem::LinearSolver::Type::umfpack};
  p.response.history = {1e-3, -0.0};
  p.response.rotations = {Mat3::Identity()};
  p.reactions = values(12, 1e3);
  c.structure->static_path = p;
  app::write_checkpoint(dir_ / "c.h5", c);
  const app::RunCheckpoint r = app::read_checkpoint(dir_ / "c.h5");
  ASSERT_TRUE(r.structure && r.structure->static_path);
  EXPECT_FALSE(r.structure->nonlinear);
  const app::StaticPathSnapshot& q = *r.structure->static_path;
  EXPECT_TRUE(q.state.u == p.state.u && q.state.previous == p.state.previous);
  EXPECT_EQ(q.state.time, p.state.time);
  EXPECT_EQ(q.state.load_factor, p.state.load_factor);
  EXPECT_EQ(q.state.step, p.state.step);
  EXPECT_EQ(q.state.nominal, p.state.nominal);
  EXPECT_EQ(q.state.size, p.state.size);
  EXPECT_EQ(q.state.tangent_solver, fem::LinearSolver::Type::umfpack);
  expect_same_response(p.response, q.response);
  EXPECT_TRUE(q.reactions == p.reactions);
}

TEST_F(RunCheckpointFile, LinearStructureHasNoNonlinearPart) {
  app::write_checkpoint(dir_ / "c.h5", structure_checkpoint(false));
  const app::RunCheckpoint r = app::read_checkpoint(dir_ / "c.h5");
  ASSERT_TRUE(r.structure);
  EXPECT_FALSE(r.structure->nonlinear);
  EXPECT_FALSE(r.structure->static_path);
  EXPECT_EQ(r.structure->step, 25);
}

// A linear transient checkpoint as format 1 wrote it (the datasets of write_checkpoint then).
TEST_F(RunCheckpointFile, FormatOneStillReads) {
  {
    io::CheckpointWriter w(dir_ / "v1.h5");
    w.attribute("format", "seiche checkpoint 1");
    w.attribute("seiche_version", "0.1.0 (git old)");
    w.attribute("case", "[structure]\n");
    for (const char* name : {"structure/u", "structure/v", "structure/a"}) {
      w.write(name, std::vector<double>{1.0, 2.0, 3.0});
    }
    w.write("structure/f", std::vector<double>{});
    w.write("structure/time", 0.5);
    w.write("structure/step", std::int64_t{50});
    for (const char* name : {"run/next_frame", "run/next_row", "run/last_frame", "run/last_row",
                             "run/next_checkpoint", "run/dt", "run/dt_min", "run/dt_max"}) {
      w.write(name, 0.0);
    }
    w.write("run/frame_times", std::vector<double>{0.0, 0.25, 0.5});
    w.attribute("csv_files", "structure_energy.csv");
    w.write("run/csv_rows", std::vector<std::int64_t>{51});
    w.commit();
  }
  const app::RunCheckpoint r = app::read_checkpoint(dir_ / "v1.h5");
  ASSERT_TRUE(r.structure);
  EXPECT_FALSE(r.structure->nonlinear);
  EXPECT_EQ(r.structure->step, 50);
  EXPECT_EQ(r.time(), 0.5);
  EXPECT_EQ(r.counters.csv_rows.at("structure_energy.csv"), 51);
}

TEST_F(RunCheckpointFile, UnknownFormatIsRefusedNamingTheReadableOnes) {
  {
    io::CheckpointWriter w(dir_ / "v9.h5");
    w.attribute("format", "seiche checkpoint 9");
    w.commit();
  }
  try {
    app::read_checkpoint(dir_ / "v9.h5");
    FAIL() << "format 9 read";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"seiche checkpoint 9\""), std::string::npos) << what;
    EXPECT_NE(what.find("\"seiche checkpoint 1\" to \"seiche checkpoint 3\""), std::string::npos)
        << what;
  }
}
