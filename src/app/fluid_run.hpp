#pragma once
// A fluid case in the one time loop (app/time_loop.hpp): sph::FluidParticipant steps the solver
// and writes its outputs (frames, CSV histories, end-of-run lines); the loop owns progress, the
// stop signal, checkpoints and failures.
#include <filesystem>

#include "app/run_totals.hpp"
#include "config/document.hpp"

namespace seiche::app {

// A new run (`restart` empty), or one that continues from checkpoint `restart` (its envelope
// checked against the case before). Runs to t_end, or until SIGINT/SIGTERM (checkpoint and
// outputs written, `interrupted`). On a numerical failure writes error_particles.vtp and throws.
RunTotals run_fluid(const config::Document& doc, const std::filesystem::path& out_dir,
                    const std::filesystem::path& restart);

}  // namespace seiche::app
