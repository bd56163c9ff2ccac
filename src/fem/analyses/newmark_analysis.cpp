#include "fem/analyses/newmark_analysis.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace seiche::fem {

namespace {

// Steps of dt to end_time ([run] t_end).
long total_steps(const AnalysisSpec& a) {
  return static_cast<long>(std::ceil(a.end_time / a.newmark.dt - 1e-9));
}

}  // namespace

NewmarkAnalysis::NewmarkAnalysis(const StructureSetup& setup,
                                 std::vector<std::string> energy_columns,
                                 StructureResponse* response)
    : setup_(setup),
      energy_columns_(std::move(energy_columns)),
      response_(response),
      total_steps_(total_steps(setup.analysis)) {}

void NewmarkAnalysis::open_outputs(const run::OutputRecord* resume) {
  std::vector<std::string> columns = energy_columns_;
  columns.insert(columns.begin(), "t [s]");
  if (!setup_.model.ground_motions.empty()) {
    columns.insert(columns.end(), {"ag_x [m/s^2]", "ag_y [m/s^2]", "ag_z [m/s^2]"});
  }
  outputs_ = std::make_unique<StructureOutputs>(setup_, "structure_energy.csv", columns, response_,
                                                resume);
}

void NewmarkAnalysis::start() {
  state_ = initial_state();
  open_outputs(nullptr);
  write_outputs(false);
}

run::StepReport NewmarkAnalysis::advance(double /*target*/) {
  take_step();
  ++step_;
  ++session_steps_;
  if (!state_.u.allFinite()) {
    throw core::NumericalError(
        fmt::format("structure: non-finite displacement at step {} (t = {} s)", step_, state_.t));
  }
  return {.dt = setup_.analysis.newmark.dt};
}

void NewmarkAnalysis::write_rows() {
  std::vector<double> row = energies();
  row.insert(row.begin(), state_.t);
  if (!setup_.model.ground_motions.empty()) {
    const Vec3 ag = ground_acceleration(setup_.model, state_.t);
    row.insert(row.end(), {ag.x(), ag.y(), ag.z()});
  }
  outputs_->rows(row, state_.t, state_.u);
}

// Rows every row_every steps (once), a frame every frame_every steps and, forced, both of the
// state now.
void NewmarkAnalysis::write_outputs(bool force) {
  if (rows_step_ != step_ && (force || step_ % setup_.analysis.row_every == 0)) {
    write_rows();
    rows_step_ = step_;
  }
  if (force || step_ % setup_.analysis.frame_every == 0) outputs_->frame(state_.u, state_.t);
}

void NewmarkAnalysis::finish() {
  write_outputs(true);
  log_summary();
}

void NewmarkAnalysis::write_checkpoint(io::CheckpointWriter& w, const std::string& group) const {
  write_dynamic(w, group, {state_, step_});
  write_solver(w, group);
  write_output_record(w, group, outputs_->record());
}

// Everything read and checked before the outputs are opened (a checkpoint that does not fit
// leaves them alone).
void NewmarkAnalysis::read_checkpoint(const io::CheckpointReader& r, const std::string& group) {
  DynamicCheckpoint saved = read_dynamic(r, group);
  read_solver(r, group);
  check_fits(setup_.dofs, saved.state);
  const run::OutputRecord record = read_output_record(r, group);
  restore_newmark(saved);
  rows_step_ = step_;  // the checkpoint's rows are in the record
  open_outputs(&record);
}

void NewmarkAnalysis::restore_newmark(const DynamicCheckpoint& saved) {
  state_ = saved.state;
  step_ = saved.step;
}

}  // namespace seiche::fem
