#include "app/structure_run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "app/input_files.hpp"
#include "app/time_loop.hpp"
#include "core/progress.hpp"
#include "core/system_info.hpp"
#include "fem/case_builder.hpp"
#include "fem/structure_solver.hpp"

namespace seiche::app {

namespace fs = std::filesystem;

RunTotals run_structure_case(const config::Document& doc, const fs::path& out_dir,
                             const fs::path& restart) {
  const auto t0 = std::chrono::steady_clock::now();
  fem::StructureSolver structure(
      fem::build_structure(doc.root(), fs::path(doc.source()).parent_path()), out_dir);
  fs::create_directories(out_dir);
  TimeLoop loop(
      {&structure},
      {.dir = out_dir,
       .progress_interval = doc.root().table("run").real("progress_interval"),
       .checkpoint = checkpoint_settings(doc.root().table("checkpoint")),
       .envelope = {.resolved_case = doc.resolved_toml(), .input_files = input_file_digest(doc)}});
  if (restart.empty()) {
    loop.start();
  } else {
    loop.resume(io::CheckpointReader(restart));
    spdlog::info("restarting from {} at t = {:.6g} s", restart.string(), structure.time());
  }
  const RunTotals totals = loop.run();
  spdlog::info("structure run done in {}, peak memory {:.1f} MiB",
               core::format_duration(
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()),
               static_cast<double>(core::peak_rss_bytes()) / (1024.0 * 1024.0));
  return totals;
}

}  // namespace seiche::app
