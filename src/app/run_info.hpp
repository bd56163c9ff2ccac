#pragma once
// run_info.json in the output folder: version, git hash, build, threads, host, case, start/end
// time and exit status (docs/conventions.md "Output folder"). Rewritten atomically at start, end.
#include <filesystem>
#include <string>

namespace seiche::app {

struct RunInfo {
  std::string case_file;
  std::string start_time;
  std::string end_time;
  std::string restarted_from;      // the checkpoint a restarted run continued from
  std::string status = "running";  // running, completed, interrupted, failed: <reason>
  int exit_code = -1;
  int threads = 1;
  long steps = 0;
  double simulated_time = 0.0;
  double wall_seconds = 0.0;
  long peak_rss_bytes = 0;
};

void write_run_info(const std::filesystem::path& path, const RunInfo& info);

}  // namespace seiche::app
