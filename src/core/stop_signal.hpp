#pragma once
// SIGINT and SIGTERM in a run (docs/conventions.md "Exit codes"): the first asks the run to stop —
// during stepping after the current step (the time loop writes a checkpoint and the outputs so
// far, then exits 130), during set-up at the next stop point (within a second: set-up loops call
// stop_point() every chunk of work; exit 130 with the run folder as it stands); a second signal
// exits at once with 130.
//
// What the run is doing is kept as a phase name (RunPhase), so that a stop or an allocation
// failure says where it happened. Test hook: with the environment variable
// SEICHE_FAIL_IN_PHASE=NAME[@N], the N-th (default: first) stop point or failure hook reached in
// the phase NAME throws std::bad_alloc; with SEICHE_STOP_AFTER_STEP=N, the stepping loop stops
// after its N-th step as after a signal (a restart from a chosen point, deterministic).
#include <string>

namespace seiche::core {

void install_stop_handlers();
bool stop_requested();

// Marks the phase `name` (a string literal) while it lives; the previous one comes back after.
// One left by an exception is remembered (failed_phase()).
class RunPhase {
 public:
  explicit RunPhase(const char* name);
  ~RunPhase();
  RunPhase(const RunPhase&) = delete;
  RunPhase& operator=(const RunPhase&) = delete;

 private:
  const char* name_;
  const char* previous_;
  int exceptions_;  // std::uncaught_exceptions() when it began
};

// The innermost phase marked now ("start-up" before any).
std::string current_phase();
// The innermost phase that an exception left, else the current one: where a failure happened.
std::string failed_phase();

// Throws core::Interrupted naming the current phase when a stop was requested, after
// failure_hook(). Costs an atomic load: call it every chunk of set-up work, outside OpenMP
// parallel regions (an exception must not leave one).
void stop_point();

// The test hook alone (for the stepping loop, which stops after a step instead): throws
// std::bad_alloc where SEICHE_FAIL_IN_PHASE says.
void failure_hook();

// The test hook SEICHE_STOP_AFTER_STEP: asks for a stop (as a signal does, without the message)
// once `steps` reaches its value.
void stop_step_hook(long steps);

}  // namespace seiche::core
