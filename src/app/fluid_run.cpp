#include "app/fluid_run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "app/input_files.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/stop_signal.hpp"
#include "io/checkpoint_store.hpp"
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

// The checkpoints of a run: when ([checkpoint]), where (the store) and their envelope; the
// participant writes its own group.
class Checkpoints {
 public:
  Checkpoints(const config::Document& doc, const fs::path& dir, const RunCheckpoint* restart)
      : schedule_(doc.root().table("checkpoint"), restart ? restart->counters.next_checkpoint : -1),
        store_(dir, schedule_.keep()),
        resolved_case_(doc.resolved_toml()),
        input_files_(input_file_digest(doc)) {}

  bool due(double t) const { return schedule_.due(t); }
  bool at_end() const { return schedule_.at_end(); }

  void write(const run::Participant& p) {
    schedule_.written(p.time());
    const fs::path path = store_.path_for(p.step_count());
    io::CheckpointWriter w(path);
    write_envelope(w, resolved_case_, input_files_);
    w.write("run/next_checkpoint", schedule_.next());
    p.write_checkpoint(w, p.name() + "/");
    w.commit();
    store_.prune();
    spdlog::info("checkpoint at t = {:.6g} s (step {}): {}", p.time(), p.step_count(),
                 path.string());
  }

 private:
  CheckpointSchedule schedule_;
  io::CheckpointStore store_;
  std::string resolved_case_;
  std::string input_files_;  // as read at the start of the run
};

// One step toward the participant's end; a numerical failure is rethrown with what the
// participant wrote about it and the checkpoint to continue from.
run::StepReport advance(run::Participant& p, const fs::path& dir) {
  try {
    return p.advance(p.end_time());
  } catch (const core::NumericalError& e) {
    const run::FailureReport report = p.failure(e);
    const std::vector<fs::path> saved = io::CheckpointStore::list(dir);
    std::string message = e.what() + report.written;
    if (!saved.empty()) {
      message += "; the last good checkpoint is " + saved.back().string() +
                 " (continue from it with --restart latest " + report.advice + ")";
    }
    throw core::NumericalError(message);
  }
}

void add(RunTotals& totals, const run::StepReport& step) {
  totals.particle_steps += step.particle_steps;
  totals.interactions += step.interactions;
  ++totals.steps;
}

}  // namespace

RunTotals run_fluid(const config::Document& doc, const fs::path& dir,
                    const RunCheckpoint* restart) {
  sph::FluidParticipant fluid(sph::build_fluid(doc.root()), run_spec(doc), dir);
  Checkpoints checkpoints(doc, dir, restart);
  core::Progress progress(fluid.end_time(), doc.root().table("run").real("progress_interval"));
  if (restart) {
    fluid.read_checkpoint(io::CheckpointReader(restart->path), fluid.name() + "/");
  } else {
    fluid.start();
  }
  RunTotals totals;
  while (!fluid.finished() && !core::stop_requested()) {
    add(totals, advance(fluid, dir));
    fluid.write_outputs(false);
    if (checkpoints.due(fluid.time())) checkpoints.write(fluid);
    if (progress.due()) progress.report(fluid.time(), fluid.step_count(), fluid.progress_tail());
  }
  progress.done();
  totals.interrupted = core::stop_requested();
  if (checkpoints.at_end() || totals.interrupted) checkpoints.write(fluid);
  fluid.finish();
  totals.simulated = fluid.time();
  totals.wall = progress.elapsed();
  spdlog::info("done: {} steps to t = {:.4f} s in {} ({:.3g} s wall per simulated s)",
               totals.steps, totals.simulated, core::format_duration(totals.wall),
               totals.wall / std::max(totals.simulated, 1e-12));
  return totals;
}

}  // namespace seiche::app
