#pragma once
// The fluid solver as a participant of the one time loop (run/participant.hpp): the solver, its
// outputs (frames, CSV histories, error_particles.vtp) and its end-of-run lines, and its part of
// a checkpoint (fluid_checkpoint.hpp).
//
// advance(target) takes one step of min(CFL dt, target - t) and lands on the target exactly
// (FluidSolver::step). Frames and energies.csv rows are due at the first step at or after each
// multiple of frame_interval and csv_interval; the initial state and (finish) the final one are
// always written. The probes are sampled every step, their rows at exactly k csv_interval
// (fluid_histories.hpp). max_step() is the CFL step of the last step: the
// next one is known only after its first force pass.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "run/participant.hpp"
#include "sph/fluid_checkpoint.hpp"
#include "sph/fluid_histories.hpp"
#include "sph/fluid_output.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/setup.hpp"

namespace seiche::sph {

// What a fluid run takes from the case besides the set-up: [run] t_end, [output]
// frame_interval, csv_interval and boundary_frames.
struct FluidRunSpec {
  double t_end = 0.0;
  double frame_interval = 0.0;
  double csv_interval = 0.0;
  bool boundary_frames = true;
};

class FluidParticipant final : public run::Participant {
 public:
  // Writes its outputs to `out_dir` (from start() or read_checkpoint() on).
  FluidParticipant(FluidSetup setup, const FluidRunSpec& spec, std::filesystem::path out_dir);

  std::string name() const override { return "fluid"; }
  double time() const override { return solver_->time(); }
  long step_count() const override { return solver_->step_count(); }
  double end_time() const override { return spec_.t_end; }
  bool finished() const override { return solver_->time() >= spec_.t_end; }
  double max_step() const override { return solver_->next_dt_estimate(); }

  void start() override;
  run::StepReport advance(double target) override;
  void write_outputs(bool force) override;
  void finish() override;
  run::FailureReport failure(const core::NumericalError& error) override;
  std::string progress_tail() const override;
  std::unique_ptr<run::SavedState> save() const override;
  void restore(const run::SavedState& state) override;
  void write_checkpoint(io::CheckpointWriter& w, const std::string& group) const override;
  void read_checkpoint(const io::CheckpointReader& r, const std::string& group) override;

  const FluidSolver& solver() const { return *solver_; }
  FluidSolver& solver() { return *solver_; }  // walls driven from outside (set_wall_motion)

 private:
  void open_outputs(const run::OutputRecord* resume);

  std::unique_ptr<FluidSolver> solver_;
  ProbeSpec probes_;
  FluidRunSpec spec_;
  std::filesystem::path dir_;
  std::unique_ptr<FluidOutput> frames_;  // from start() or read_checkpoint() on
  std::unique_ptr<FluidHistories> histories_;
  FluidCounters counters_;
  double particle_steps_ = 0.0, interactions_ = 0.0;  // of this session, for the throughput
  std::chrono::steady_clock::time_point started_;
  std::size_t output_phase_;
};

}  // namespace seiche::sph
