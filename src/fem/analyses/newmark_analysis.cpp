#include "fem/analyses/newmark_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace seiche::fem {

namespace {

// Steps of dt to end_time ([run] t_end).
long total_steps(const AnalysisSpec& a) {
  return static_cast<long>(std::ceil(a.end_time / a.newmark.dt - 1e-9));
}

// Units of dt / 2^max_substep_level in a sub-step of dt / 2^level.
long phase_units(int level) {
  return 1L << (max_substep_level - level);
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

int NewmarkAnalysis::set_substep_level(int level) {
  level_ = std::clamp(level, 0, max_substep_level);
  while (phase_ % phase_units(level_) != 0) ++level_;
  return level_;
}

run::StepReport NewmarkAnalysis::advance(double /*target*/) {
  const double h = std::ldexp(setup_.analysis.newmark.dt, -level_);  // dt / 2^level
  take_step(h);
  ++session_steps_;
  if (!state_.u.allFinite()) {
    throw core::NumericalError(fmt::format(
        "structure: non-finite displacement at step {} (t = {} s)", step_ + 1, state_.t));
  }
  phase_ += phase_units(level_);
  if (phase_ == phase_units(0)) phase_ = 0, ++step_;
  return {.dt = h};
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

// Rows every row_every whole steps (once), a frame every frame_every whole steps and, forced,
// both of the state now.
void NewmarkAnalysis::write_outputs(bool force) {
  if (phase_ != 0 && !force) return;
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
  write_dynamic(w, group, saved_newmark());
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
  if (saved.substep_level < 0 || saved.substep_level > max_substep_level ||
      saved.substep_phase < 0 || saved.substep_phase >= phase_units(0) ||
      saved.substep_phase % phase_units(saved.substep_level) != 0) {
    throw core::InputError(fmt::format(
        "structure: a checkpoint's sub-step state (level {}, phase {}) is not one of this seiche",
        saved.substep_level, saved.substep_phase));
  }
  state_ = saved.state;
  step_ = saved.step;
  level_ = saved.substep_level;
  phase_ = saved.substep_phase;
}

}  // namespace seiche::fem
