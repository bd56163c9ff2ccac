#pragma once
// The time loop of a fluid case over the participant interface (run/participant.hpp):
// sph::FluidParticipant steps the solver and writes its outputs, frames, CSV histories and end
// of run lines; this loop owns progress, the stop signal, the checkpoint schedule, store and
// envelope, and failure handling. Temporary: app/time_loop, one loop for every participant,
// takes its place.
#include <filesystem>

#include "app/run_checkpoint.hpp"
#include "app/run_totals.hpp"
#include "config/document.hpp"

namespace seiche::app {

// A new run, or (`restart`, read and checked against the case) one that continues from that
// checkpoint. Runs to t_end, or until SIGINT/SIGTERM (checkpoint and outputs written,
// `interrupted`). On a numerical failure writes error_particles.vtp and throws.
RunTotals run_fluid(const config::Document& doc, const std::filesystem::path& out_dir,
                    const RunCheckpoint* restart);

}  // namespace seiche::app
