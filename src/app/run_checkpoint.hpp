#pragma once
// Checkpoints of a structure run (HDF5, io/checkpoint_file.hpp; formats 1-3, until the
// structure joins the one time loop, whose checkpoints are app/checkpoint_envelope.hpp's): the
// structure's dynamic state under "structure/" (a nonlinear transient adds the solver's state
// and the committed material history under "structure/nonlinear/"), the time loop's output
// counters under "run/", and as root attributes the format, the code version and the resolved
// case it was written with. (A fluid run's checkpoint: the fluid's group, written and read by
// sph::FluidParticipant, in the one loop's envelope.)
//
// Format "seiche checkpoint 3" (written): 2 + "structure/static/" (nonlinear static runs), and
// the optional root attribute "input_files" (the digest of the mesh and record files read).
// Format 2 added "structure/nonlinear/"; files of formats 1 and 2 still read (they have no
// static part, format 1 no nonlinear part).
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
#include "fem/nonlinear_static.hpp"
#include "fem/nonlinear_transient.hpp"
#include "fem/structure_response.hpp"
#include "fem/transient.hpp"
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
  std::optional<StructureSnapshot> structure;
  OutputCounters counters;
  std::string resolved_case;  // the resolved TOML of the run that wrote it
  std::string input_files;    // app::input_file_digest() of that run ("" in older checkpoints)
  std::string version;        // seiche version and git hash
  double time() const { return structure ? structure->state.t : 0.0; }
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
