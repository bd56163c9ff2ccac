#pragma once
// Facts about the running process and machine for run_info.json and the run summary.
#include <string>

namespace seiche::core {

// Peak resident set size of this process, in bytes.
long peak_rss_bytes();
// Current resident set size of this process, in bytes (/proc/self/statm; 0 if unavailable).
long current_rss_bytes();
// Memory the kernel could give a new process now without swapping (/proc/meminfo MemAvailable),
// in bytes; 0 if unavailable.
long available_memory_bytes();
std::string host_name();
// Local time, ISO 8601.
std::string now_iso8601();
int max_threads();

}  // namespace seiche::core
