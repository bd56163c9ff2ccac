#pragma once
// Checkpoints of a run (HDF5, io/checkpoint_file.hpp): the fluid solver's snapshot under
// "fluid/", the structure's group "structure/" (written and read by fem::StructureSolver,
// fem/structure_checkpoint.hpp, with its own output record), the time loop's output counters
// under "run/", and as root attributes the format, the code version and the resolved case it was
// written with. A coupled run holds both parts (and the coupling adds its own group).
//
// Format "seiche checkpoint 4" (written): the structure's output record moved from "run/" into
// "structure/outputs/" (run/frame_times and run/csv_rows then count the fluid's outputs only).
// Format 3 added "structure/static/" (nonlinear static runs) and the optional root attribute
// "input_files" (the digest of the mesh and record files read); 2 "structure/nonlinear/". Files
// of formats 1 to 3 still read here; their structure group is refused by the structure (no
// record of its outputs under its group).
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/table_view.hpp"
#include "io/checkpoint_file.hpp"
#include "io/csv_writer.hpp"
#include "sph/fluid_solver.hpp"

namespace seiche::app {

// Where the time loop stands in its outputs, so that a restart continues the series exactly.
struct OutputCounters {
  double next_frame = 0.0;
  double next_row = 0.0;
  double last_frame = -1.0;
  double last_row = -1.0;
  double next_checkpoint = 0.0;
  double dt = 0.0, dt_min = 1e300, dt_max = 0.0;  // time-step statistics so far
  std::vector<double> frame_times;                // frames written
  std::map<std::string, std::int64_t> csv_rows;   // rows written, by CSV file name
};

struct RunCheckpoint {
  std::optional<sph::SolverSnapshot> fluid;
  // The time of the "structure/" group when the file has one (its participant reads the rest).
  std::optional<double> structure_time;
  OutputCounters counters;
  std::string resolved_case;  // the resolved TOML of the run that wrote it
  std::string input_files;    // app::input_file_digest() of that run ("" in older checkpoints)
  std::string version;        // seiche version and git hash
  std::filesystem::path path;  // the file it was read from
  double time() const { return fluid ? fluid->t : structure_time.value_or(0.0); }
};

// The groups a participant writes itself (the structure's), after the fluid's.
using WriteGroups = std::function<void(io::CheckpointWriter&)>;
void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& checkpoint,
                      const WriteGroups& groups = {});
// When to write checkpoints ([checkpoint] of the case): every `interval` simulated seconds
// and/or every `wall_interval` wall seconds, and at the end.
class CheckpointSchedule {
 public:
  // `next` is the next simulated checkpoint time (from the checkpoint of a restart), or < 0.
  CheckpointSchedule(const config::TableView& checkpoint, double next);
  bool due(double t) const;
  // A checkpoint was written at simulated time t: schedules the next one.
  void written(double t);
  double next() const { return next_; }
  int keep() const { return keep_; }
  bool at_end() const { return at_end_; }

 private:
  using Clock = std::chrono::steady_clock;
  double interval_, wall_interval_, next_;
  int keep_;
  bool at_end_;
  Clock::time_point last_ = Clock::now();
};

// A CSV history of a run: new, or (restart) continued after the rows the checkpoint counted for
// that file name. Throws InputError when the checkpoint does not know the file.
std::unique_ptr<io::CsvWriter> open_history(const std::filesystem::path& path,
                                            const std::vector<std::string>& columns,
                                            const RunCheckpoint* restart);

// "0.1.0 (git abc1234)": the code that writes a checkpoint (compared on restart).
std::string code_version();
// Throws InputError for a file that is not a checkpoint of seiche.
RunCheckpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace seiche::app
