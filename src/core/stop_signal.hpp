#pragma once
// SIGINT and SIGTERM in a run (docs/conventions.md "Exit codes"): the first asks the time loop to
// stop after the current step (it writes a checkpoint and the outputs so far, then exits 130); a
// second one exits at once with 130.
namespace seiche::core {

void install_stop_handlers();
bool stop_requested();

}  // namespace seiche::core
