#pragma once
// `seiche run` and `seiche check`.
#include <cstdint>
#include <string>
#include <vector>

namespace seiche::app {

struct RunOptions {
  std::string case_file;  // empty: the built-in default case
  std::string output_dir;
  int threads = 0;  // 0: OpenMP's default
  std::vector<std::string> overrides;
  bool overwrite = false;
  std::string restart;  // "latest" or a checkpoint file; empty: a new run
  std::string log_level = "info";
  bool quiet = false;
  std::uint64_t max_memory = 0;  // bytes (--max-memory 8G); 0: the memory available
  bool force = false;            // run past the memory and disk estimates
};

int run_case(const RunOptions& options);
int check_case(const RunOptions& options);

}  // namespace seiche::app
