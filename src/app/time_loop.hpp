#pragma once
// The one time loop of seiche: drives one or more participants (run/participant.hpp: the fluid,
// the structure, later the coupler) to their ends, and owns what every run shares — progress
// lines, the stop signal (SIGINT/SIGTERM stop after the current step with a checkpoint), the
// checkpoint schedule and store with the envelope (app/checkpoint_envelope.hpp), end-of-run
// totals and failure handling (a checkpoint of the last good state, the participant's diagnosis
// and where to continue). It knows no physics.
//
// Uncoupled participants each advance toward their own end; the one whose time is smallest
// goes next (ties: the order given), so that each takes exactly the steps it takes alone.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "app/checkpoint_envelope.hpp"
#include "app/checkpoint_schedule.hpp"
#include "app/run_totals.hpp"
#include "core/progress.hpp"
#include "io/checkpoint_store.hpp"
#include "run/participant.hpp"

namespace seiche::app {

struct LoopSettings {
  std::filesystem::path dir;        // the run folder (checkpoints/ inside)
  double progress_interval = 10.0;  // wall s between progress lines
  CheckpointSettings checkpoint;
  Envelope envelope;  // what every checkpoint carries (the loop fills in the participants)
};

class TimeLoop {
 public:
  // The first participant is the primary one: its time and steps name the run's progress,
  // totals and checkpoint files.
  TimeLoop(std::vector<run::Participant*> participants, LoopSettings settings);
  // A new run: the participants' outputs of the initial state.
  void start();
  // A restart from `r` (its envelope checked against the case before): the loop's schedule
  // and each participant's group.
  void resume(const io::CheckpointReader& r);
  // Steps every participant to its end, or until SIGINT/SIGTERM (checkpoint written,
  // `interrupted`). A NumericalError of a step ends the run (see fail()).
  RunTotals run();

 private:
  bool all_finished() const;
  run::Participant& next_to_advance() const;
  void advance(run::Participant& p, RunTotals& totals);
  std::filesystem::path checkpoint();
  std::string progress_tail() const;
  [[noreturn]] void fail(run::Participant& p, const core::NumericalError& e);

  std::vector<run::Participant*> parts_;
  LoopSettings settings_;
  CheckpointSchedule schedule_;
  io::CheckpointStore store_;
  std::optional<core::Progress> progress_;
  long last_checkpoint_step_ = -1;  // of the primary participant (none: -1)
};

// Throws InputError when a checkpoint (at `path`, envelope `e`) does not hold the state of the
// participants `names`.
void check_participants(const Envelope& e, const std::vector<std::string>& names,
                        const std::filesystem::path& path);

}  // namespace seiche::app
