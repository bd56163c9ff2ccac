#pragma once
// Checkpoints of a fluid run (HDF5, io/checkpoint_file.hpp), until the fluid is a participant
// of the one time loop (app/time_loop.hpp, whose checkpoints carry the envelope of
// app/checkpoint_envelope.hpp and one group per participant, as the structure's do): the fluid
// solver's snapshot under "fluid/", the run's output counters under "run/", and as root
// attributes the format, the code version, the resolved case and the digest of the input files
// it was written with.
//
// Format "seiche checkpoint 3" (written); files of formats 1 and 2 still read (their fluid part).
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/checkpoint_envelope.hpp"
#include "app/checkpoint_schedule.hpp"
#include "config/table_view.hpp"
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
  OutputCounters counters;
  std::string resolved_case;  // the resolved TOML of the run that wrote it
  std::string input_files;    // app::input_file_digest() of that run ("" in older checkpoints)
  std::string version;        // seiche version and git hash
  double time() const { return fluid ? fluid->t : 0.0; }
};

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& checkpoint);
// The [checkpoint] settings of a case.
CheckpointSettings checkpoint_settings(const config::TableView& checkpoint);
// A CSV history of a run: new, or (restart) continued after the rows the checkpoint counted for
// that file name. Throws InputError when the checkpoint does not know the file.
std::unique_ptr<io::CsvWriter> open_history(const std::filesystem::path& path,
                                            const std::vector<std::string>& columns,
                                            const RunCheckpoint* restart);

// Throws InputError for a file that is not a checkpoint of seiche.
RunCheckpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace seiche::app
