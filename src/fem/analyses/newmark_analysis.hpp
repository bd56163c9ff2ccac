#pragma once
// What the two Newmark analyses (linear_transient.hpp, nonlinear_transient.hpp) share: a fixed
// step dt (advance() takes one step of dt whatever its target: the effective matrix is factorised
// for it) to total_steps = ceil(t_end / dt - 1e-9) steps of [run] t_end, decided by the step
// count; the outputs structure_energy.csv (t, the analysis's energy and reaction columns, the
// ground acceleration ag_x ag_y ag_z [m/s^2] when the model has ground motions) and
// structure_nodes.csv with a row every row_every steps ([output] csv_interval / dt), a frame every
// frame_every steps (frame_interval / dt) and both of the final state; the Newmark state (u, v,
// a, f, t, step) in the checkpoint group (fem/structure_checkpoint.hpp). A step may be taken
// in sub-steps of dt / 2^level (set_substep_level: a coupling's reduced step), the level
// changing between them; the step counts, and the rows and frames come, once the sub-steps have
// made up the whole step (the checkpoint carries the part taken).
#include <memory>
#include <string>
#include <vector>

#include "fem/analyses/structure_analysis.hpp"
#include "fem/structure_checkpoint.hpp"
#include "fem/structure_outputs.hpp"
#include "fem/structure_setup.hpp"

namespace seiche::fem {

class NewmarkAnalysis : public StructureAnalysis {
 public:
  double time() const override { return state_.t; }
  long step_count() const override { return step_; }
  double end_time() const override { return setup_.analysis.end_time; }
  bool finished() const override { return step_ >= total_steps_; }
  double max_step() const override { return setup_.analysis.newmark.dt; }
  const DynamicState* dynamic_state() const override { return &state_; }
  int set_substep_level(int level) override;
  int substep_level() const override { return level_; }
  bool at_whole_step() const override { return phase_ == 0; }

  void start() override;
  run::StepReport advance(double target) override;
  void write_outputs(bool force) override;
  void finish() override;
  void write_checkpoint(io::CheckpointWriter& w, const std::string& group) const override;
  void read_checkpoint(const io::CheckpointReader& r, const std::string& group) override;

 protected:
  // `energy_columns`: the history columns after t; `response`: the frames' material history
  // (nonlinear), or null.
  NewmarkAnalysis(const StructureSetup& setup, std::vector<std::string> energy_columns,
                  StructureResponse* response);

  // The state at t = 0.
  virtual DynamicState initial_state() = 0;
  // One step of h (dt or a sub-step) of state_ (throws core::NumericalError).
  virtual void take_step(double h) = 0;
  // The history columns after t at state_.
  virtual std::vector<double> energies() const = 0;
  // The analysis's own part of the checkpoint group, and back (called before the Newmark state
  // is checked against the case).
  virtual void write_solver(io::CheckpointWriter& w, const std::string& group) const = 0;
  virtual void read_solver(const io::CheckpointReader& r, const std::string& group) = 0;
  // The summary line of finish().
  virtual void log_summary() const = 0;

  // The state and step count of a SavedState, and back.
  DynamicCheckpoint saved_newmark() const { return {state_, step_, level_, phase_}; }
  void restore_newmark(const DynamicCheckpoint& saved);
  int frames() const { return outputs_ ? outputs_->frames() : 0; }
  long session_steps() const { return session_steps_; }

  const StructureSetup& setup_;
  DynamicState state_;

 private:
  void open_outputs(const run::OutputRecord* resume);
  void write_rows();

  std::vector<std::string> energy_columns_;
  StructureResponse* response_;
  long total_steps_;
  long step_ = 0;
  long session_steps_ = 0;  // taken since start() or read_checkpoint() (sub-steps included)
  int level_ = 0;           // of the next sub-step: dt / 2^level_
  long phase_ = 0;          // of the current step taken, in units of dt / 2^max_substep_level
  long rows_step_ = -1;     // the step whose rows were written last
  std::unique_ptr<StructureOutputs> outputs_;
};

}  // namespace seiche::fem
