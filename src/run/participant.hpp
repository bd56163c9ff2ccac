#pragma once
// The participant interface: what every solver offers the one time loop of seiche (app/), so
// that a fluid run, a structural run and a coupled run are the same loop over one or more
// participants. Modelled on preCICE's adapter API (advance(dt) returning the largest step the
// participant can take next, and write/read checkpoint actions around an implicit window),
// written for seiche: the loop owns progress, the stop signal, the checkpoint schedule and store,
// end-of-run totals and failure handling; a participant owns its physics, its state and its
// outputs, and knows nothing of the loop's bookkeeping.
//
// The life of a participant in one run:
//   construct (reads nothing from the output folder, writes nothing)
//   start()                      a new run: opens the outputs and writes the t = 0 ones
//   or read_checkpoint(r, g)     a restart: restores the state, continues the outputs
//   while !finished():
//     advance(target)            one step toward `target` (lands on it exactly when it gets there)
//     write_outputs(false)       the frames and CSV rows due now
//     [write_checkpoint(w, g)]   when the loop's schedule says so
//   finish()                     the final outputs (the final frame unless written, end-of-run
//                                CSV files) and the participant's own summary lines in the log
//
// Implicit coupling windows use save() / restore() (in memory, cheap: no re-assembly, no new
// symbolic factorisation) instead of files.
#include <limits>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "io/checkpoint_file.hpp"

namespace seiche::run {

// What one advance() did, for the loop's totals and the summary.
struct StepReport {
  double dt = 0.0;              // the step taken [s] (a static path: its pseudo-time step)
  double particle_steps = 0.0;  // particles advanced (fluid), for throughput figures
  double interactions = 0.0;    // neighbour interactions of the step (fluid)
};

// Where a participant stands for the progress line: `position` of `end` (simulated time and
// end time for time-stepping analyses; a path's fraction done of 1 for a static path).
struct ProgressPoint {
  double position = 0.0;
  double end = 1.0;
};

// A copy of a participant's whole state in memory (what restore() takes back); each participant
// derives its own.
class SavedState {
 public:
  virtual ~SavedState() = default;
};

// What a participant says after a NumericalError of advance(): whether its state is still the
// last good one (a structural step that failed after its bisections undoes itself; a fluid step
// that produced non-finite values cannot), what it wrote about the failure ("; N non-finite
// particles written to DIR/error_particles.vtp", "" when nothing), where its last good state
// stands ("step 12, t = 0.012 s"), and how to continue, as the loop's message goes on after
// "continue from it with " ("--restart latest --set fluid.time.cfl=<lower>").
struct FailureReport {
  bool state_is_last_good = false;
  std::string written;
  std::string state;
  std::string advice;
};

class Participant {
 public:
  virtual ~Participant() = default;

  // "fluid", "structure": its checkpoint group and its name in the log.
  virtual std::string name() const = 0;
  // Its simulated time [s] (a nonlinear static path: its frame time, the pseudo-time under load
  // control and the increment number under path-following control).
  virtual double time() const = 0;
  // Steps taken since t = 0 (a restart counts on from the checkpoint).
  virtual long step_count() const = 0;
  // Its own end (t_end of the run, a static path's end, 0 for a one-shot analysis).
  virtual double end_time() const = 0;
  // Whether it has reached its end; decided by step counts where the step is fixed, never by
  // comparing accumulated times alone.
  virtual bool finished() const = 0;
  // The largest step it can take next [s] (the CFL limit of the fluid, the fixed dt of a Newmark
  // analysis; +inf for a one-shot analysis).
  virtual double max_step() const = 0;
  // Whether a checkpoint can continue it (false for linear static and modal analyses).
  virtual bool restartable() const { return true; }

  // A new run: creates its outputs and writes those of the initial state.
  virtual void start() = 0;
  // One step toward `target` (>= time()): of min(max_step(), target - time()); a step that
  // would reach or pass `target` lands on it exactly. Throws core::NumericalError; failure()
  // then says what state is left.
  virtual StepReport advance(double target) = 0;
  // The frames and CSV rows due at the current time; `force`: also those not yet due (the final
  // state), unless one was written at this very time.
  virtual void write_outputs(bool force) = 0;
  // The end of the run (completed or interrupted, not failed): the final frame unless written,
  // end-of-run files, and its summary lines in the log.
  virtual void finish() = 0;

  // After a NumericalError of advance(): writes what helps to find the cause (the offending
  // particles or elements) and says whether the state is the last good one (see above).
  virtual FailureReport failure(const core::NumericalError& error) = 0;
  // The tail of the progress line ("dt 1.2e-05 s  max|v| 3.1 m/s ...").
  virtual std::string progress_tail() const = 0;
  virtual ProgressPoint progress() const { return {time(), end_time()}; }

  // Its whole state in memory, and back (implicit coupling windows; tests).
  virtual std::unique_ptr<SavedState> save() const = 0;
  virtual void restore(const SavedState& state) = 0;

  // Its state and output counters as datasets under `group` ("fluid/"), and back (a restart:
  // the outputs continue after what the checkpoint counted). read_checkpoint throws
  // core::InputError when the group is missing or does not fit this participant (another
  // analysis, other particle or DOF counts), before any output file is touched.
  virtual void write_checkpoint(io::CheckpointWriter& w, const std::string& group) const = 0;
  virtual void read_checkpoint(const io::CheckpointReader& r, const std::string& group) = 0;
};

inline constexpr double no_step_limit = std::numeric_limits<double>::infinity();

}  // namespace seiche::run
