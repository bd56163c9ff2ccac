#include "app/fluid_run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "app/input_files.hpp"
#include "app/time_loop.hpp"
#include "core/progress.hpp"
#include "sph/fluid_participant.hpp"
#include "sph/setup.hpp"

namespace seiche::app {

namespace fs = std::filesystem;

namespace {

sph::FluidRunSpec run_spec(const config::Document& doc) {
  const config::TableView output = doc.root().table("output");
  return {.t_end = doc.root().table("run").real("t_end"),
          .frame_interval = output.real("frame_interval"),
          .csv_interval = output.real("csv_interval"),
          .boundary_frames = output.boolean("boundary_frames")};
}

LoopSettings loop_settings(const config::Document& doc, const fs::path& dir) {
  return {.dir = dir,
          .progress_interval = doc.root().table("run").real("progress_interval"),
          .checkpoint = checkpoint_settings(doc.root().table("checkpoint")),
          .envelope = {.resolved_case = doc.resolved_toml(), .input_files = input_file_digest(doc)}};
}

}  // namespace

RunTotals run_fluid(const config::Document& doc, const fs::path& dir, const fs::path& restart) {
  sph::FluidParticipant fluid(sph::build_fluid(doc.root()), run_spec(doc), dir);
  TimeLoop loop({&fluid}, loop_settings(doc, dir));
  if (restart.empty()) {
    loop.start();
  } else {
    loop.resume(io::CheckpointReader(restart));
    spdlog::info("restarting from {} at t = {:.6g} s", restart.string(), fluid.time());
  }
  const RunTotals totals = loop.run();
  spdlog::info("done: {} steps to t = {:.4f} s in {} ({:.3g} s wall per simulated s)",
               totals.steps, totals.simulated, core::format_duration(totals.wall),
               totals.wall / std::max(totals.simulated, 1e-12));
  return totals;
}

}  // namespace seiche::app
