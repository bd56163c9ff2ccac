#pragma once
// The coupled fluid and structure as one participant of the time loop (run/participant.hpp),
// in the explicit staggered scheme of the reference model (docs/theory-coupling.md): for each
// coupling step [t0, t1] of the structure's own step dt_s,
//   1. the structure steps to t1 under the fluid's load averaged over the previous step
//      (zero over the first: the reference model's zero initial pressure on the structure);
//   2. the interface particles get their positions at t0 and t1 (InterfaceMotion) and the fluid
//      subcycles from t0 to t1 in equal sub-steps of at most its CFL step (n = ceil of the rest
//      over the last CFL step, re-planned after each sub-step), the last one landing on t1;
//   3. the fluid's load (coupling/load_transfer.hpp) after each sub-step, weighted by the
//      sub-step, is averaged over the step for the next one;
//   4. the largest interface displacement of the step is checked against max_displacement * dp
//      (a warning with the place and time, or the end of the run; or, displacement_check =
//      "reduce", the structure is set back to t0 and takes the step again as a sub-step of
//      dt_s / 2^j, j raised by ceil(log2(displacement / limit)), at most 10 levels; the next
//      coupling step is the next sub-step, and j falls by one again after a sub-step that moved
//      less than a quarter of the limit, where the sub-steps taken align with the longer one).
//      The sub-steps are whole coupling steps (the fluid lands on each, the load is averaged
//      over each); the structure counts and writes its outputs at whole steps of dt_s only
//      (fem/analyses/newmark_analysis.hpp), and so does coupling.csv.
// The fluid's steps are the loop's steps (progress, stop signal); the structure advances once per
// coupling step.
//
// The implicit scheme (scheme = "implicit") iterates each coupling step as a Dirichlet-Neumann
// fixed point on the structure's displacement at t1 with Aitken's dynamic relaxation (Irons &
// Tuck 1969; Kuettler & Wall 2008, Comput. Mech. 43:61-72, eq. 44): from the states at t0 (kept
// in memory, run::Participant::save), pass k moves the interface to the relaxed displacement
// d~_k, subcycles the fluid to t1 and takes its load F_k — at t1 (implicit_load = "end", the
// default: the Newmark step's equilibrium at t1 wants the load at t1) or averaged over the
// sub-steps ("mean": about the load at the step's middle, half a step late, which feeds a
// growing oscillation once the coupling step is long against the fluid's response,
// docs/theory-coupling.md) —, and solves the structure from t0 under F_k to d_k; the residual
// r_k = d_k - d~_k gives
//     w_k = -w_{k-1} r_{k-1} . (r_k - r_{k-1}) / |r_k - r_{k-1}|^2,   d~_{k+1} = d~_k + w_k r_k,
// until |r_k| <= tolerance |d_k - u(t0)| (or max_iterations, with a warning). d~_1 is the
// structure under the previous step's load (the explicit predictor). With displacement_check =
// "reduce" a step whose predictor, or whose converged interface, moves more than the limit is
// taken again from t0 (both participants restored) as a shorter sub-step, as above. One
// advance() is one whole coupling step; the fluid's frames and probes come at the coupling
// steps. Outputs: the fluid's and the structure's own, and coupling.csv (one row per whole step
// of the structure at multiples of csv_interval):
// t, the total fluid force on the structure (averaged over the structure's step), the work the
// fluid did on it, the largest interface displacement of a coupling step within the structure's
// step, the wetted area and the peak wall pressure, the passes of the last coupling step and
// the coupling steps the structure's step took (1 unless reduced).
//
// Checkpoints: the fluid's and the structure's groups under the coupling's, and the coupling's own
// state (the interface's motion over the current step, the step's load and its running sums, the
// structure at the step's start, the counters and the rows of coupling.csv), so that a restart
// from a stop in the middle of a coupling step continues it bit for bit (fixed thread count).
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "coupling/coupling_spec.hpp"
#include "coupling/interface.hpp"
#include "coupling/interface_motion.hpp"
#include "coupling/load_transfer.hpp"
#include "fem/structure_solver.hpp"
#include "io/csv_writer.hpp"
#include "run/participant.hpp"
#include "sph/fluid_participant.hpp"

namespace seiche::coupling {

class Coupler final : public run::Participant {
 public:
  // `fluid` holds the interface wall `spec.fluid_wall` made from `interface`; `csv_interval`:
  // [output] csv_interval.
  Coupler(const CouplingSpec& spec, Interface interface,
          std::unique_ptr<sph::FluidParticipant> fluid,
          std::unique_ptr<fem::StructureSolver> structure, double csv_interval,
          std::filesystem::path out_dir);

  std::string name() const override { return "coupling"; }
  double time() const override { return fluid_->time(); }
  long step_count() const override { return fluid_->step_count(); }
  double end_time() const override { return fluid_->end_time(); }
  bool finished() const override {
    return fluid_->finished() || (structure_->finished() && !s_.open);
  }
  double max_step() const override { return fluid_->max_step(); }
  bool restartable() const override { return structure_->restartable(); }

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

  const Interface& interface() const { return interface_; }
  const InterfaceLoad& last_load() const { return last_load_; }

 private:
  run::StepReport advance_explicit(double target);
  run::StepReport advance_implicit(double target);
  // The passes of an implicit coupling step from the states at t0, the first from the interface
  // at displacements `relaxed` (coupler.hpp).
  run::StepReport iterate_step(double target, const InterfaceState& from, Eigen::VectorXd relaxed,
                               const run::SavedState& fluid_t0,
                               const run::SavedState& structure_t0);
  // The structure from its state `at_t0` (null: as it is) under step_load_ to t1; its
  // displacements.
  const Eigen::VectorXd& step_structure(const run::SavedState* at_t0);
  // The fluid from t0 to min(t1, target) with the interface moving from `from` to where
  // displacements d put it; load_sum_ and force_sum_ over the pass.
  run::StepReport fluid_pass(double target, const InterfaceState& from, const Eigen::VectorXd& d);
  // The interface's motion over [t0, t1] from `from` to `to`, and the step's load sums reset.
  void begin_pass(const InterfaceState& from, InterfaceState to);
  void sample_load(double dt, const Eigen::VectorXd& d);
  // The fluid's next target on the way to `end`: the rest of the coupling step cut into equal
  // sub-steps of at most its last CFL step (no sliver of a step to land on `end`).
  double sub_target(double end) const;
  static std::vector<std::string> history_columns();
  InterfaceState interface_state(const Eigen::VectorXd& u) const;
  // The fluid's current load on the structure at displacements u (spec_.loads).
  InterfaceLoad interface_load(const Eigen::VectorXd& u) const;
  const Eigen::VectorXd& displacement() const;
  void open_step();
  void close_step();
  void check_displacement(const InterfaceState& from, const InterfaceState& to);
  // displacement_check = "reduce": where the step from t0 moved the interface by `moved`, more
  // than the limit, sets the structure back to `at_t0` with a finer sub-step and says so (true);
  // false where the step stands (within the limit, or at the finest sub-step).
  bool refine_step(double moved, const run::SavedState& at_t0);
  // After a coupling step within a quarter of the limit: a longer sub-step next (reduce).
  void coarsen_step();
  double displacement_limit() const;
  void read_whole_step(const io::CheckpointReader& r, const std::string& state_group);

  CouplingSpec spec_;
  Interface interface_;
  std::unique_ptr<sph::FluidParticipant> fluid_;
  std::unique_ptr<fem::StructureSolver> structure_;
  InterfaceMotion* motion_ = nullptr;  // owned by the fluid's interface wall
  const sph::Wall* wall_ = nullptr;    // the fluid's interface wall
  long rows_every_;  // coupling steps between rows of coupling.csv (csv_interval / dt_s)
  std::filesystem::path dir_;
  std::optional<io::CsvWriter> history_;

  struct Saved;  // save(): both participants, the interface's motion and the StepState
  // What a coupling step carries over and the summary's counts (saved and checkpointed whole).
  struct StepState {
    Eigen::VectorXd step_load;  // applied over the current coupling step
    Eigen::VectorXd load_sum;   // sum of load dt over the sub-steps so far
    Eigen::VectorXd u_start;    // the structure at the step's start
    Vec3 force_sum = Vec3::Zero(), peak_force = Vec3::Zero();
    double t0 = 0.0, t1 = 0.0;
    double work = 0.0;  // of the fluid on the structure [J]
    double step_displacement = 0.0, max_displacement = 0.0;
    double first_contact = -1.0;  // the first time the fluid pressed on the wet face [s]
    double peak_force_time = 0.0;
    bool open = false;
    long steps = 0;  // coupling steps closed
    long warnings = 0, total_iterations = 0, unconverged = 0;
    int iterations = 1;  // passes of the last coupling step
    // The coupling steps of the structure's current step (more than one where reduced): their
    // force * dt and time summed, their largest interface displacement, their number.
    Vec3 whole_force_sum = Vec3::Zero();
    double whole_time = 0.0, whole_displacement = 0.0;
    long pieces = 0;
    long reduced_steps = 0;  // structure steps taken in sub-steps
    int finest_level = 0;    // the shortest sub-step: dt_s / 2^finest_level
  };
  StepState s_;
  InterfaceLoad last_load_;
  bool structure_failed_ = false;
  double wall_fluid_ = 0.0, wall_structure_ = 0.0, wall_coupling_ = 0.0;
};

}  // namespace seiche::coupling
