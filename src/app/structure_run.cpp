#include "app/structure_run.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <chrono>
#include <functional>

#include "app/input_files.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/stop_signal.hpp"
#include "core/system_info.hpp"
#include "fem/assembly.hpp"
#include "fem/base_excitation.hpp"
#include "fem/case_builder.hpp"
#include "fem/material_state.hpp"
#include "fem/modal.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/output.hpp"
#include "fem/static_analysis.hpp"
#include "fem/transient.hpp"
#include "io/checkpoint_store.hpp"
#include "io/csv_writer.hpp"

namespace seiche::app {

namespace fs = std::filesystem;

namespace {

struct Run {
  fem::StructureCase& c;
  const fem::DofMap& dofs;
  const fem::Assembler& asmb;
  fs::path out;
  const config::Document& doc;
  const RunCheckpoint* restart;  // null: a new run
};

// Probe-set displacement columns "ux_12 [m]" ...
std::vector<std::string> probe_columns(const Run& r) {
  std::vector<std::string> cols = {"t [s]"};
  if (r.c.analysis.probe_set.empty()) return cols;
  for (int n : fem::node_set(r.c.model.mesh, r.c.analysis.probe_set)) {
    for (const char* d : {"ux", "uy", "uz"}) cols.push_back(fmt::format("{}_{} [m]", d, n));
  }
  return cols;
}

std::vector<double> probe_row(const Run& r, double t, const Eigen::VectorXd& u) {
  std::vector<double> row = {t};
  if (r.c.analysis.probe_set.empty()) return row;
  for (int n : fem::node_set(r.c.model.mesh, r.c.analysis.probe_set)) {
    for (int d = 0; d < 3; ++d) row.push_back(r.dofs.count[n] ? u[r.dofs.first[n] + d] : 0.0);
  }
  return row;
}

// The sum of the reactions over every node: force and moment components (each DOF once).
std::array<double, 6> total_reaction(const Run& r, const Eigen::VectorXd& reactions) {
  std::array<double, 6> total{};
  for (int n = 0; n < r.c.model.mesh.nodes(); ++n) {
    for (int d = 0; d < r.dofs.count[n]; ++d) total[d] += reactions[r.dofs.first[n] + d];
  }
  return total;
}

// One row per support (the DOFs it prescribes; a DOF shared by two supports appears in both)
// and a last row, support = -1, with every prescribed DOF counted once (the total reaction).
void write_reactions(const Run& r, const Eigen::VectorXd& reactions) {
  io::CsvWriter csv(r.out / "structure_reactions.csv",
                    {"support", "Fx [N]", "Fy [N]", "Fz [N]", "Mx [N m]", "My [N m]", "Mz [N m]"});
  for (std::size_t s = 0; s < r.c.model.supports.size(); ++s) {
    const fem::Support& sup = r.c.model.supports[s];
    std::vector<double> row = {static_cast<double>(s), 0, 0, 0, 0, 0, 0};
    for (int n : sup.nodes) {
      for (int d = 0; d < r.dofs.count[n]; ++d) {
        if (sup.dofs[d]) row[1 + d] += reactions[r.dofs.first[n] + d];
      }
    }
    csv.row(row);
  }
  std::vector<double> total = {-1};
  for (double c : total_reaction(r, reactions)) total.push_back(c);
  csv.row(total);
}

// Largest nodal translation (rotations excluded), m.
double max_translation(const Run& r, const Eigen::VectorXd& u) {
  double m = 0.0;
  for (int n = 0; n < r.c.model.mesh.nodes(); ++n) {
    for (int d = 0; d < std::min(3, r.dofs.count[n]); ++d) {
      m = std::max(m, std::abs(u[r.dofs.first[n] + d]));
    }
  }
  return m;
}

void run_static(const Run& r) {
  const fem::StaticResult s = fem::solve_static(r.asmb, 0.0, r.c.analysis.solver);
  spdlog::info(
      "static: assembly {:.3f} s, factorisation {:.3f} s, solve {:.3f} s; max |u| = {:.6g} m, "
      "strain energy {:.6g} J",
      s.assembly_s, s.factor_s, s.solve_s, max_translation(r, s.u), s.strain_energy);
  fem::StructureWriter w(r.out);
  w.write(r.c.model, r.dofs, s.u, 0.0);
  write_reactions(r, s.reactions);
  io::CsvWriter nodes(r.out / "structure_nodes.csv", probe_columns(r));
  nodes.row(probe_row(r, 0.0, s.u));
}

// structure_modes.csv: frequency, period, participation factors and effective-mass ratios (per
// mode and summed) along x, y, z; a frame per mode shape.
void run_modal(const Run& r) {
  const bool lumped = r.c.analysis.lumped_mass;
  const fem::ModalResult m =
      fem::solve_modal(r.asmb, {.modes = r.c.analysis.modes, .lumped_mass = lumped});
  const fem::ModalParticipation p = fem::modal_participation(r.asmb, m, lumped);
  io::CsvWriter csv(r.out / "structure_modes.csv",
                    {"mode", "frequency [Hz]", "period [s]", "gamma_x [kg^0.5]", "gamma_y [kg^0.5]",
                     "gamma_z [kg^0.5]", "mass ratio x [-]", "mass ratio y [-]", "mass ratio z [-]",
                     "sum ratio x [-]", "sum ratio y [-]", "sum ratio z [-]"});
  fem::StructureWriter w(r.out);
  const auto ratio = [&](const Vec3& mass) {
    Vec3 q = Vec3::Zero();
    for (int d = 0; d < 3; ++d) q[d] = p.total_mass[d] > 0.0 ? mass[d] / p.total_mass[d] : 0.0;
    return q;
  };
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < m.frequency.size(); ++i) {
    const Vec3 q = ratio(p.effective_mass[i]);
    sum += q;
    spdlog::info(
        "mode {}: f = {:.6g} Hz (T = {:.4g} s), effective mass x/y/z {:.1f}/{:.1f}/{:.1f} %", i + 1,
        m.frequency[i], 1.0 / m.frequency[i], 100 * q.x(), 100 * q.y(), 100 * q.z());
    const Vec3& g = p.gamma[i];
    csv.row({static_cast<double>(i + 1), m.frequency[i], 1.0 / m.frequency[i], g.x(), g.y(), g.z(),
             q.x(), q.y(), q.z(), sum.x(), sum.y(), sum.z()});
    const Eigen::VectorXd phi = m.modes.col(static_cast<Eigen::Index>(i));
    w.write(r.c.model, r.dofs, phi / std::max(phi.cwiseAbs().maxCoeff(), 1e-300),
            static_cast<double>(i + 1));  // "time" = mode number; shapes scaled to max 1
  }
  spdlog::info(
      "the {} modes hold {:.1f}/{:.1f}/{:.1f} % of the mass in x/y/z ({:.6g} kg; 90% is the "
      "usual aim of a modal superposition: add modes for a direction below it)",
      m.frequency.size(), 100 * sum.x(), 100 * sum.y(), 100 * sum.z(), p.total_mass.x());
}

// error_elements.vtu of a failed nonlinear run: the elements around the node of the global DOF
// `dof` (the largest residual) at the last converged state u, with the stresses and material
// state of the committed history; the sentence naming it for the error, or "" (no DOF known).
std::string write_error_elements(const Run& r, fem::StructureResponse& resp, int dof,
                                 const Eigen::VectorXd& u, double time) {
  if (dof < 0 || u.size() != r.dofs.total) return "";
  const int node = r.dofs.node_of(dof);
  io::UnstructuredGrid grid = fem::structure_grid(r.c.model, r.dofs, u, time, &resp);
  for (io::DataArray& d : fem::material_state_arrays(resp)) grid.cell_data.push_back(std::move(d));
  const std::vector<int> cells = fem::elements_of_node(r.c.model.mesh, node);
  const fs::path path = r.out / "error_elements.vtu";
  io::write_vtu(path, fem::subset_cells(grid, cells));
  return fmt::format("; the {} elements around node {} at the last converged state: {}",
                     cells.size(), node, path.string());
}

// The history columns, with the ground acceleration's after them when the model has ground
// motions.
std::vector<std::string> with_ground_motion(const Run& r, std::vector<std::string> columns) {
  if (!r.c.model.ground_motions.empty()) {
    columns.insert(columns.end(), {"ag_x [m/s^2]", "ag_y [m/s^2]", "ag_z [m/s^2]"});
  }
  return columns;
}

// The outputs of the incremental analyses (Newmark loops, nonlinear static path):
// structure.pvd frames, a history CSV (structure_energy.csv, structure_load_displacement.csv)
// and the probe-node CSV, continued after a restart, and the checkpoints with the output
// counters of the run. `response`, when given (nonlinear runs), gives the frames the stresses
// of the material history and the material state arrays (fem::StructureWriter::write).
class StructureOutputs {
 public:
  StructureOutputs(const Run& r, const std::string& history_file,
                   const std::vector<std::string>& history_columns,
                   fem::StructureResponse* response = nullptr)
      : r_(r),
        response_(response),
        writer_(r.out),
        schedule_(checkpoint_settings(r.doc.root().table("checkpoint")),
                  r.restart ? r.restart->counters.next_checkpoint : -1),
        store_(r.out, schedule_.keep()),
        history_(
            open_history(r.out / history_file, with_ground_motion(r, history_columns), r.restart)),
        nodes_(open_history(r.out / "structure_nodes.csv", probe_columns(r), r.restart)),
        input_files_(input_file_digest(r.doc)) {
    if (r.restart) writer_.resume(r.restart->counters.frame_times);
  }

  // The rows of step `step` at state s (`energy`: the energy columns after t) and its frame
  // when due.
  void record(long step, const fem::DynamicState& s, std::vector<double> energy) {
    if (!s.u.allFinite()) {
      throw core::NumericalError(
          fmt::format("structure: non-finite displacement at step {} (t = {} s)", step, s.t));
    }
    energy.insert(energy.begin(), s.t);
    if (!r_.c.model.ground_motions.empty()) {
      const Vec3 ag = fem::ground_acceleration(r_.c.model, s.t);
      energy.insert(energy.end(), {ag.x(), ag.y(), ag.z()});
    }
    rows(energy, s.t, s.u);
    if (step % r_.c.analysis.output_every == 0) frame(s.u, s.t);
  }

  // One row of the history CSV and the probe row of u at (frame) time t.
  void rows(const std::vector<double>& history, double t, const Eigen::VectorXd& u) {
    history_->row(history);
    nodes_->row(probe_row(r_, t, u));
  }

  // A frame of u at time t, unless the last frame is at that time.
  void frame(const Eigen::VectorXd& u, double t) {
    if (!writer_.frame_times().empty() && writer_.frame_times().back() == t) return;
    writer_.write(r_.c.model, r_.dofs, u, t, {}, response_);
  }
  void frame(const fem::DynamicState& s) { frame(s.u, s.t); }

  bool checkpoint_due(double t) const { return schedule_.due(t); }
  bool checkpoint_at_end() const { return schedule_.at_end(); }

  // Writes the checkpoint of `snapshot` (at time snapshot.state.t) with the outputs written so
  // far (frames written after it are dropped again by a restart); returns its path.
  fs::path checkpoint(StructureSnapshot snapshot) {
    const double t = snapshot.state.t;
    const long step = snapshot.step;
    schedule_.written(t);
    RunCheckpoint c{.structure = std::move(snapshot),
                    .resolved_case = r_.doc.resolved_toml(),
                    .input_files = input_files_};
    c.counters.next_checkpoint = schedule_.next();
    c.counters.frame_times = writer_.frame_times();
    for (const io::CsvWriter* csv : {history_.get(), nodes_.get()}) {
      c.counters.csv_rows[csv->path().filename().string()] = static_cast<std::int64_t>(csv->rows());
    }
    const fs::path path = store_.path_for(step);
    write_checkpoint(path, c);
    store_.prune();
    spdlog::info("checkpoint at t = {:.6g} s (step {}): {}", t, step, path.string());
    return path;
  }

  // The end of a Newmark loop at `step`, state s: a checkpoint (written by `checkpoint`) at the
  // end or after an interruption, the final frame unless step had one (a restart drops it), and
  // the loop's totals.
  template <class Checkpoint>
  void finish_time_loop(RunTotals& totals, long step, const fem::DynamicState& s,
                        const core::Progress& progress, Checkpoint&& checkpoint) {
    totals.interrupted = core::stop_requested();
    if (checkpoint_at_end() || totals.interrupted) checkpoint();
    if (step % r_.c.analysis.output_every != 0) frame(s);
    totals.simulated = s.t;
    totals.wall = progress.elapsed();
  }

  int frames() const { return writer_.frames(); }

 private:
  const Run& r_;
  fem::StructureResponse* response_;
  fem::StructureWriter writer_;
  CheckpointSchedule schedule_;
  io::CheckpointStore store_;
  std::unique_ptr<io::CsvWriter> history_, nodes_;
  std::string input_files_;  // as read at the start of the run
};

// The equilibrium path of a nonlinear static analysis: a frame every output_every increments
// (and the last), one row per increment in structure_load_displacement.csv, the reactions of
// the last converged increment. The frame "time" is the pseudo-time under load control and the
// increment number under the path-following controls (their load factor need not increase); it
// is also the time of [checkpoint] interval. A restart continues the path of `restart` exactly.
class NonlinearStaticRun {
 public:
  explicit NonlinearStaticRun(const Run& r)
      : r_(r),
        resp_(r.asmb, r.c.analysis.kinematics),
        opt_(options(r)),
        ns_(resp_, opt_),
        out_(r, "structure_load_displacement.csv", path_columns(), &resp_) {}

  RunTotals run() {
    fem::StaticState s = start();
    core::Progress progress(1.0, r_.doc.root().table("run").real("progress_interval"));
    long written = s.step;
    try {
      ns_.run(
          s,
          [&](const fem::StaticState& st, const fem::StaticIncrement& inc) {
            totals_.iterations += inc.iterations;
            totals_.cuts += inc.cuts;
            reactions_ = inc.reactions;
            log_step(st, inc);
            write(st, frame_time(st), inc.reactions, inc);
            if (st.step % r_.c.analysis.output_every == 0) written = st.step;
            if (out_.checkpoint_due(frame_time(st))) checkpoint(st);
            if (progress.due()) {
              progress.report(fraction(st), st.step,
                              fmt::format("load factor {:.4g}", st.load_factor));
            }
          },
          [] { return core::stop_requested(); });
    } catch (const core::NumericalError& e) {
      progress.done();
      fail(e, s, written);
    }
    progress.done();
    const bool interrupted = core::stop_requested();
    if (out_.checkpoint_at_end() || interrupted) checkpoint(s);
    if (s.step > written) frame(s);  // the final state (a restart drops it)
    write_reactions(r_, reactions_.size() ? reactions_ : Eigen::VectorXd::Zero(r_.dofs.total));
    spdlog::info(
        "nonlinear static: {} increments, {} Newton iterations, {} bisections; load factor "
        "{:.6g}, max |u| = {:.6g} m; {} frames",
        s.step, totals_.iterations, totals_.cuts, s.load_factor, max_translation(r_, s.u),
        out_.frames());
    RunTotals t;
    t.steps = s.step;
    t.simulated = frame_time(s);
    t.wall = progress.elapsed();
    t.interrupted = interrupted;
    return t;
  }

 private:
  struct Counts {
    long iterations = 0, cuts = 0;
  };

  // The initial state (with its row and frame), or the checkpoint's path state and history.
  fem::StaticState start() {
    if (!r_.restart) {
      fem::StaticState s = ns_.initial_state();
      write(s, 0.0, Eigen::VectorXd::Zero(r_.dofs.total), fem::StaticIncrement{});
      return s;
    }
    const StructureSnapshot& snap = *r_.restart->structure;
    if (!snap.static_path) {
      throw core::InputError(
          "the checkpoint holds no nonlinear static path (written by a transient run): restart "
          "with the case it was written with");
    }
    const StaticPathSnapshot& path = *snap.static_path;
    if (path.state.u.size() != r_.dofs.total) {
      throw core::InputError(fmt::format(
          "the checkpoint does not fit this case: {} structural DOFs where the case has {}; "
          "restart with the case the checkpoint was written with",
          path.state.u.size(), r_.dofs.total));
    }
    resp_.restore(path.response);
    reactions_ = path.reactions;
    return path.state;
  }

  // A checkpoint of converged state s: u and the frame time as the structure state, the path.
  fs::path checkpoint(const fem::StaticState& s) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.u.size());
    return out_.checkpoint({.state = {.u = s.u, .v = zero, .a = zero, .t = frame_time(s)},
                            .step = s.step,
                            .static_path = StaticPathSnapshot{s, resp_.snapshot(), reactions_}});
  }

  // An increment failed after its bisections, with s the last converged state: its checkpoint,
  // then its frame (unless written; after the checkpoint, so that a restart drops it again),
  // the elements around the worst DOF, and the error with where to continue.
  [[noreturn]] void fail(const core::NumericalError& e, const fem::StaticState& s, long written) {
    if (!s.u.allFinite()) throw e;
    const fs::path path = checkpoint(s);
    if (s.step > written) frame(s);
    throw core::NumericalError(fmt::format(
        "{}{}; the last converged state (increment {}, load factor {:.6g}) is in {}: continue "
        "from it with `--restart latest` and another max_cuts or max_iterations of "
        "[structure.nonlinear] (--set structure.nonlinear.max_cuts=<more>)",
        e.what(), error_elements(s), s.step, s.load_factor, path.string()));
  }

  static fem::NonlinearStaticOptions options(const Run& r) {
    fem::NonlinearStaticOptions o = r.c.analysis.nonlinear;
    const int node = r.c.analysis.control_node, comp = r.c.analysis.control_component;
    if (node < 0) return o;
    if (comp >= r.dofs.count[node]) {
      throw core::InputError(fmt::format(
          "[structure.nonlinear] control_dof: node {} of control_set has no rotation DOFs "
          "(a brick node); use ux, uy or uz",
          node));
    }
    o.control_dof = r.dofs.first[node] + comp;
    return o;
  }

  std::vector<std::string> path_columns() const {
    std::vector<std::string> cols = {"step", "t [s]", "load factor", "max |u| [m]"};
    if (opt_.control_dof >= 0) cols.push_back("u_control [m or rad]");
    for (std::size_t k = 0; k < r_.c.model.supports.size(); ++k) {
      for (const char* d : {"Fx", "Fy", "Fz"})
        cols.push_back(fmt::format("support{} {} [N]", k, d));
    }
    cols.insert(cols.end(), {"iterations", "bisections"});
    return cols;
  }

  void write(const fem::StaticState& s, double t, const Eigen::VectorXd& reactions,
             const fem::StaticIncrement& inc) {
    if (s.step % r_.c.analysis.output_every == 0) frame(s);
    std::vector<double> row = {static_cast<double>(s.step), s.time, s.load_factor,
                               max_translation(r_, s.u)};
    if (opt_.control_dof >= 0) row.push_back(s.u[opt_.control_dof]);
    for (const fem::Support& sup : r_.c.model.supports) {
      double f[3] = {0, 0, 0};
      for (int n : sup.nodes) {
        for (int d = 0; d < 3 && d < r_.dofs.count[n]; ++d) {
          if (sup.dofs[d]) f[d] += reactions[r_.dofs.first[n] + d];
        }
      }
      row.insert(row.end(), {f[0], f[1], f[2]});
    }
    row.insert(row.end(), {static_cast<double>(inc.iterations), static_cast<double>(inc.cuts)});
    out_.rows(row, t, s.u);
  }

  std::string error_elements(const fem::StaticState& s) {
    return write_error_elements(r_, resp_, ns_.failed_dof(), s.u, frame_time(s));
  }

  void frame(const fem::StaticState& s) { out_.frame(s.u, frame_time(s)); }

  double frame_time(const fem::StaticState& s) const {
    return opt_.control == fem::PathControl::load ? s.time : static_cast<double>(s.step);
  }

  // Share of the path done, for the progress line.
  double fraction(const fem::StaticState& s) const {
    switch (opt_.control) {
      case fem::PathControl::load:
        return s.time / opt_.end_time;
      case fem::PathControl::displacement:
        return s.u[opt_.control_dof] / opt_.control_value;
      case fem::PathControl::arc_length:
        return std::max(s.load_factor / opt_.max_load_factor,
                        static_cast<double>(s.step) / opt_.max_steps);
    }
    return 0.0;
  }

  void log_step(const fem::StaticState& s, const fem::StaticIncrement& inc) const {
    spdlog::info("increment {}: load factor {:.6g}{}, {}{}", s.step, s.load_factor,
                 opt_.control_dof >= 0 ? fmt::format(", u_control {:.6g}", s.u[opt_.control_dof])
                                       : std::string(),
                 inc.reason, inc.cuts ? fmt::format(" (after {} bisections)", inc.cuts) : "");
  }

  const Run& r_;
  fem::StructureResponse resp_;
  fem::NonlinearStaticOptions opt_;
  fem::NonlinearStatic ns_;
  StructureOutputs out_;
  Eigen::VectorXd reactions_;
  Counts totals_;
};

// Throws InputError when the Newmark state of a checkpoint does not fit the case.
void check_fits(const Run& r, const fem::DynamicState& s) {
  const auto n = static_cast<Eigen::Index>(r.dofs.total);
  if (s.u.size() != n || s.v.size() != n || s.a.size() != n) {
    throw core::InputError(fmt::format(
        "the checkpoint does not fit this case: {} structural DOFs where the case has {}; "
        "restart with the case the checkpoint was written with",
        s.u.size(), n));
  }
}

// Steps of dt to end_time.
long total_steps(const fem::AnalysisSpec& a) {
  return static_cast<long>(std::ceil(a.end_time / a.newmark.dt - 1e-9));
}

// The nonlinear Newmark time loop: frames every output_every steps (with the material state),
// structure_energy.csv (kinetic energy, work of the internal and external forces) and the probe
// nodes every step, checkpoints as TransientLoop (with the solver's state and the committed
// material history and nodal rotations); a restart continues `restart`. When a step fails after
// its bisections, the last converged state is checkpointed and framed before the error goes on.
class NonlinearTransientLoop {
 public:
  explicit NonlinearTransientLoop(const Run& r)
      : r_(r),
        a_(r.c.analysis),
        resp_(r.asmb, r.c.analysis.kinematics),
        nm_(resp_, a_.newmark, a_.nonlinear.newton, a_.solver),
        s_(start()),
        out_(r, "structure_energy.csv",
             {"t [s]", "kinetic [J]", "internal work [J]", "external work [J]", "reaction Fx [N]",
              "reaction Fy [N]", "reaction Fz [N]"},
             &resp_) {
    if (!r.restart) record();
  }

  RunTotals run() {
    RunTotals totals;
    core::Progress progress(a_.end_time, r_.doc.root().table("run").real("progress_interval"));
    const long steps = total_steps(a_);
    long iterations = 0, substeps = 0;
    try {
      while (step_ < steps && !core::stop_requested()) {
        const fem::NonlinearStepReport rep = nm_.step(s_);
        iterations += rep.iterations;
        substeps += rep.substeps - 1;
        ++step_;
        ++totals.steps;
        record();
        if (out_.checkpoint_due(s_.t)) checkpoint();
        if (progress.due()) {
          progress.report(
              s_.t, step_,
              fmt::format("{:.1f} Newton iterations per step",
                          static_cast<double>(iterations) / static_cast<double>(totals.steps)));
        }
      }
    } catch (const core::NumericalError& e) {
      progress.done();
      fail(e);
    }
    progress.done();
    out_.finish_time_loop(totals, step_, s_, progress, [this] { checkpoint(); });
    spdlog::info(
        "nonlinear transient: {} steps of {} s to t = {:.6g} s, {} Newton iterations, {} "
        "extra substeps from bisections, {} frames",
        step_, a_.newmark.dt, s_.t, iterations, substeps, out_.frames());
    return totals;
  }

 private:
  // The initial state, or the checkpoint's (before the outputs are opened, so that a checkpoint
  // that does not fit leaves them alone). The committed history first: restore() names the
  // sizes when the checkpoint is of another model (the case file the same, a mesh file changed).
  fem::DynamicState start() {
    if (!r_.restart) return nm_.initial_state(0.0);
    const StructureSnapshot& snap = *r_.restart->structure;
    if (!snap.nonlinear) {
      throw core::InputError(
          "the checkpoint holds no material history (written by a linear transient run): "
          "restart with the case it was written with");
    }
    resp_.restore(snap.nonlinear->response);
    nm_.set_state(snap.nonlinear->solver);
    check_fits(r_, snap.state);
    step_ = snap.step;
    return snap.state;
  }

  void record() {
    const auto f = total_reaction(r_, nm_.reactions(s_));
    out_.record(
        step_, s_,
        {nm_.kinetic_energy(s_), nm_.internal_work(), nm_.external_work(), f[0], f[1], f[2]});
  }

  fs::path checkpoint() {
    return out_.checkpoint({.state = s_,
                            .step = step_,
                            .nonlinear = NonlinearStructureSnapshot{.solver = nm_.state(),
                                                                    .response = resp_.snapshot()}});
  }

  // The step failed with everything at the last converged step: its checkpoint, then its frame
  // (after the checkpoint, so that a restart drops it again), then the error with where to
  // continue.
  [[noreturn]] void fail(const core::NumericalError& e) {
    if (!s_.u.allFinite()) throw e;  // nothing converged to keep
    const fs::path path = checkpoint();
    out_.frame(s_);
    const std::string elements = write_error_elements(r_, resp_, nm_.failed_dof(), s_.u, s_.t);
    throw core::NumericalError(fmt::format(
        "{}{}; the last converged state (step {}, t = {:.6g} s) is in {}: continue from it with "
        "`--restart latest --set structure.nonlinear.max_cuts=<more>` (a restart may change "
        "max_cuts and max_iterations of [structure.nonlinear]; a shorter dt needs a new run)",
        e.what(), elements, step_, s_.t, path.string()));
  }

  const Run& r_;
  const fem::AnalysisSpec& a_;
  fem::StructureResponse resp_;
  fem::NonlinearNewmark nm_;
  long step_ = 0;  // (before s_: start() sets it)
  fem::DynamicState s_;
  StructureOutputs out_;
};

// The Newmark time loop with its outputs and checkpoints (a restart continues `restart`).
class TransientLoop {
 public:
  explicit TransientLoop(const Run& r)
      : r_(r),
        a_(r.c.analysis),
        nm_(r.asmb, a_.newmark),
        s_(start()),
        out_(r, "structure_energy.csv",
             {"t [s]", "kinetic [J]", "strain [J]", "reaction Fx [N]", "reaction Fy [N]",
              "reaction Fz [N]"}) {
    if (!r.restart) record();
  }

  RunTotals run() {
    RunTotals totals;
    core::Progress progress(a_.end_time, r_.doc.root().table("run").real("progress_interval"));
    const long steps = total_steps(a_);
    while (step_ < steps && !core::stop_requested()) {
      nm_.step(s_);
      ++step_;
      ++totals.steps;
      record();
      if (out_.checkpoint_due(s_.t)) checkpoint();
      if (progress.due()) {
        progress.report(s_.t, step_, fmt::format("max |u| {:.3e} m", max_translation(r_, s_.u)));
      }
    }
    progress.done();
    out_.finish_time_loop(totals, step_, s_, progress, [this] { checkpoint(); });
    spdlog::info("transient: {} steps of {} s to t = {:.6g} s, {} frames", step_, a_.newmark.dt,
                 s_.t, out_.frames());
    return totals;
  }

 private:
  // The initial state, or the checkpoint's (checked before the outputs are opened).
  fem::DynamicState start() {
    if (!r_.restart) return nm_.initial_state(0.0);
    check_fits(r_, r_.restart->structure->state);
    step_ = r_.restart->structure->step;
    return r_.restart->structure->state;
  }

  void record() {
    const auto f = total_reaction(r_, nm_.reactions(s_));
    out_.record(step_, s_, {nm_.kinetic_energy(s_), nm_.strain_energy(s_), f[0], f[1], f[2]});
  }
  void checkpoint() { out_.checkpoint({.state = s_, .step = step_}); }

  const Run& r_;
  const fem::AnalysisSpec& a_;
  const fem::Newmark nm_;
  long step_ = 0;  // (before s_: start() sets it)
  fem::DynamicState s_;
  StructureOutputs out_;
};

}  // namespace

RunTotals run_structure_case(const config::Document& doc, const fs::path& out_dir,
                             const RunCheckpoint* restart) {
  const auto t0 = std::chrono::steady_clock::now();
  fem::StructureCase c = fem::build_structure(doc.root(), fs::path(doc.source()).parent_path());
  const fem::DofMap dofs = fem::number_dofs(c.model);
  const fem::Assembler asmb(c.model, dofs);
  spdlog::info("structure: {} nodes, {} elements, {} DOFs ({} free), {} assembly colours",
               c.model.mesh.nodes(), c.model.mesh.elements(), dofs.total, dofs.free,
               asmb.colours());
  fs::create_directories(out_dir);
  const Run r{c, dofs, asmb, out_dir, doc, restart};
  const std::string& type = c.analysis.type;
  RunTotals totals;
  if (type == "static") {
    run_static(r);
  } else if (type == "modal") {
    run_modal(r);
  } else if (type == "nonlinear_static") {
    totals = NonlinearStaticRun(r).run();
  } else if (type == "nonlinear_transient") {
    totals = NonlinearTransientLoop(r).run();
  } else {
    totals = TransientLoop(r).run();
  }
  spdlog::info("structure run done in {}, peak memory {:.1f} MiB",
               core::format_duration(
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()),
               static_cast<double>(core::peak_rss_bytes()) / (1024.0 * 1024.0));
  return totals;
}

}  // namespace seiche::app
