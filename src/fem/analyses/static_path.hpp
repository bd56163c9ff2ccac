#pragma once
// The nonlinear static analysis (the equilibrium path in increments, fem/nonlinear_static.hpp)
// as a participant: advance() takes one converged increment (with its bisections). Outputs: a
// frame every output_every increments and of the last, one row per increment in
// structure_load_displacement.csv (step, t [s], load factor, max |u| [m], u_control [m or rad]
// with a control DOF, the reaction Fx Fy Fz [N] of every support, iterations, bisections) and
// structure_nodes.csv, and at the end structure_reactions.csv of the last converged increment.
// Its time is the frame time: the pseudo-time under load control and the increment number under
// the path-following controls (their load factor need not increase), also the time of the
// checkpoint schedule; its progress is the share of the path done. A restart continues the path
// of its checkpoint exactly.
#include <Eigen/Core>
#include <memory>

#include "fem/analyses/structure_analysis.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/structure_outputs.hpp"
#include "fem/structure_response.hpp"
#include "fem/structure_setup.hpp"

namespace seiche::fem {

class StaticPath final : public StructureAnalysis {
 public:
  // Throws core::InputError when the control DOF is a rotation of a brick node.
  explicit StaticPath(const StructureSetup& setup);

  double time() const override { return frame_time(); }
  long step_count() const override { return state_.step; }
  // The frame time of the nominal end (load control: end_time; else the nominal increments).
  double end_time() const override;
  bool finished() const override { return path_.path_done(state_); }
  double max_step() const override;

  void start() override;
  run::StepReport advance(double target) override;
  void write_outputs(bool force) override;
  void finish() override;
  run::FailureReport failure(const core::NumericalError& error) override;
  std::string progress_tail() const override;
  run::ProgressPoint progress() const override { return {fraction(), 1.0}; }

  std::unique_ptr<run::SavedState> save() const override;
  void restore(const run::SavedState& state) override;
  void write_checkpoint(io::CheckpointWriter& w, const std::string& group) const override;
  void read_checkpoint(const io::CheckpointReader& r, const std::string& group) override;
  void set_external_load(NodalLoadFunction load) override;

 private:
  double frame_time() const;
  double fraction() const;
  std::vector<std::string> path_columns() const;
  void write_row();
  void log_increment(const StaticIncrement& increment) const;
  void open_outputs(const run::OutputRecord* resume);

  const StructureSetup& setup_;
  StructureResponse response_;
  NonlinearStaticOptions options_;
  NonlinearStatic path_;
  StaticState state_;
  // The reactions and Newton figures of the state's increment (zero at the initial state), and
  // the reactions of the last converged increment (structure_reactions.csv; empty: none yet).
  StaticIncrement increment_;
  Eigen::VectorXd reactions_;
  long iterations_ = 0, cuts_ = 0;  // this session
  long framed_step_ = 0;            // the last increment with a due frame
  long rows_step_ = -1;             // the increment whose row was written last
  std::unique_ptr<StructureOutputs> outputs_;
};

}  // namespace seiche::fem
