// A temporary thin driver of fem::StructureSolver through the participant interface, until the
// one time loop (app/time_loop) drives every run: start or read_checkpoint; while not finished:
// advance, write_outputs, a checkpoint when the [checkpoint] schedule says so; then the
// checkpoint at the end or after an interruption, and finish(). After a NumericalError whose
// state is the last good one, that state is checkpointed before its frame (so that a restart
// drops the frame again) and the error says where to continue.
#include "app/structure_run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "app/input_files.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/stop_signal.hpp"
#include "core/system_info.hpp"
#include "fem/case_builder.hpp"
#include "fem/structure_solver.hpp"
#include "io/checkpoint_store.hpp"

namespace seiche::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* group = "structure/";

class StructureDriver {
 public:
  StructureDriver(fem::StructureSolver& structure, const config::Document& doc, const fs::path& out,
                  const RunCheckpoint* restart)
      : structure_(structure),
        schedule_(doc.root().table("checkpoint"), restart ? restart->counters.next_checkpoint : -1),
        store_(out, schedule_.keep()),
        resolved_case_(doc.resolved_toml()),
        input_files_(input_file_digest(doc)),
        progress_interval_(doc.root().table("run").real("progress_interval")) {}

  RunTotals run(const RunCheckpoint* restart) {
    if (restart) {
      const io::CheckpointReader reader(restart->path);
      structure_.read_checkpoint(reader, group);
    } else {
      structure_.start();
    }
    core::Progress progress(structure_.progress().end, progress_interval_);
    RunTotals totals;
    try {
      loop(progress, totals);
    } catch (const core::NumericalError& e) {
      progress.done();
      fail(e);
    }
    progress.done();
    totals.interrupted = core::stop_requested();
    if (structure_.restartable() && (schedule_.at_end() || totals.interrupted)) checkpoint();
    structure_.finish();
    totals.simulated = structure_.time();
    totals.wall = progress.elapsed();
    return totals;
  }

 private:
  void loop(core::Progress& progress, RunTotals& totals) {
    while (!structure_.finished() && !core::stop_requested()) {
      structure_.advance(structure_.end_time());
      ++totals.steps;
      structure_.write_outputs(false);
      if (structure_.restartable() && schedule_.due(structure_.time())) checkpoint();
      if (progress.due()) {
        progress.report(structure_.progress().position, structure_.step_count(),
                        structure_.progress_tail());
      }
    }
  }

  // Writes the checkpoint of the state now with the outputs written so far; returns its path.
  fs::path checkpoint() {
    const double t = structure_.time();
    schedule_.written(t);
    RunCheckpoint envelope{.resolved_case = resolved_case_, .input_files = input_files_};
    envelope.counters.next_checkpoint = schedule_.next();
    const fs::path path = store_.path_for(structure_.step_count());
    write_checkpoint(path, envelope,
                     [this](io::CheckpointWriter& w) { structure_.write_checkpoint(w, group); });
    store_.prune();
    spdlog::info("checkpoint at t = {:.6g} s (step {}): {}", t, structure_.step_count(),
                 path.string());
    return path;
  }

  // What the structure wrote about the failure; when its state is the last good one, its
  // checkpoint, then its frame, and the error with where to continue.
  [[noreturn]] void fail(const core::NumericalError& e) {
    const run::FailureReport report = structure_.failure(e);
    if (!report.state_is_last_good) throw e;
    const fs::path path = checkpoint();
    structure_.write_outputs(true);
    throw core::NumericalError(fmt::format(
        "{}{}; the last converged state (step {}, t = {:.6g} s) is in {}: continue from it with "
        "`--restart latest {}`",
        e.what(), report.written, structure_.step_count(), structure_.time(), path.string(),
        report.advice));
  }

  fem::StructureSolver& structure_;
  CheckpointSchedule schedule_;
  io::CheckpointStore store_;
  std::string resolved_case_;
  std::string input_files_;  // as read at the start of the run
  double progress_interval_;
};

}  // namespace

RunTotals run_structure_case(const config::Document& doc, const fs::path& out_dir,
                             const RunCheckpoint* restart) {
  const auto t0 = std::chrono::steady_clock::now();
  fem::StructureSolver structure(
      fem::build_structure(doc.root(), fs::path(doc.source()).parent_path()), out_dir);
  fs::create_directories(out_dir);
  const RunTotals totals = StructureDriver(structure, doc, out_dir, restart).run(restart);
  spdlog::info("structure run done in {}, peak memory {:.1f} MiB",
               core::format_duration(
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()),
               static_cast<double>(core::peak_rss_bytes()) / (1024.0 * 1024.0));
  return totals;
}

}  // namespace seiche::app
