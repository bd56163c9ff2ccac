#pragma once
// Checkpoints of a run (HDF5, io/checkpoint_file.hpp): the fluid's state and output counters
// under "fluid/" (written and read by the fluid itself, sph/fluid_checkpoint.hpp), the
// structure's dynamic state under "structure/" (a nonlinear transient adds the solver's state
// and the committed material history under "structure/nonlinear/"), the time loop's next
// checkpoint time and (a structure run) its output counters under "run/", and as root
// attributes the format, the code version and the resolved case it was written with. A coupled
// run holds both parts (and the coupling adds its own group).
//
// Format "seiche checkpoint 3" (written): 2 + "structure/static/" (nonlinear static runs), and
// the optional root attribute "input_files" (the digest of the mesh and record files read).
// Format 2 added "structure/nonlinear/"; files of formats 1 and 2 still read (they have no
// static part, format 1 no nonlinear part). A fluid checkpoint keeps its output counters under
// "fluid/outputs/" (before: "run/"); the fluid refuses an older one, naming why (the format
// itself is bumped with the checkpoint envelope of the one time loop).
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/table_view.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/structure_response.hpp"
#include "fem/transient.hpp"
#include "io/checkpoint_file.hpp"
#include "io/csv_writer.hpp"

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

// What a nonlinear transient adds: the solver's own state and the response's committed
// material history and nodal rotations.
struct NonlinearStructureSnapshot {
  fem::NonlinearNewmarkState solver;
  fem::StructureResponse::Snapshot response;
};

// What a nonlinear static analysis holds: the path state (its u is also the snapshot's
// state.u), the committed material history and nodal rotations, and the reactions of the last
// converged increment (the run's final reactions CSV).
struct StaticPathSnapshot {
  fem::StaticState state;
  fem::StructureResponse::Snapshot response;
  Eigen::VectorXd reactions;
};

// The structure's Newmark state and the number of steps taken (and, for a nonlinear transient,
// the rest of its state; for a nonlinear static analysis, u and the frame time in `state` and
// the path in `static_path`).
struct StructureSnapshot {
  fem::DynamicState state;
  long step = 0;
  std::optional<NonlinearStructureSnapshot> nonlinear;
  std::optional<StaticPathSnapshot> static_path;
};

struct RunCheckpoint {
  std::filesystem::path path;        // the file it was read from
  std::optional<double> fluid_time;  // "fluid/time" where it holds a fluid group
  std::optional<StructureSnapshot> structure;
  OutputCounters counters;
  std::string resolved_case;  // the resolved TOML of the run that wrote it
  std::string input_files;    // app::input_file_digest() of that run ("" in older checkpoints)
  std::string version;        // seiche version and git hash
  double time() const { return fluid_time ? *fluid_time : structure ? structure->state.t : 0.0; }
};

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& checkpoint);
// The root attributes of a checkpoint (format, code version, the resolved case and the input
// files' digest), for a run whose parts write their own groups (the fluid).
void write_envelope(io::CheckpointWriter& w, const std::string& resolved_case,
                    const std::string& input_files);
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
