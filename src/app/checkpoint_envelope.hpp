#pragma once
// A checkpoint file of a run (HDF5, io/checkpoint_file.hpp): the envelope as root attributes —
// the format, the code version, the resolved case, the digest of the input files it read and
// the participants it holds — the loop's own state under "loop/", and one group per participant
// ("fluid/", "structure/"; "coupling/" is reserved for the coupler). What a participant keeps
// in its group is its own business (sph/, fem/); the envelope lets a restart refuse a file of
// another case, of edited inputs or of other participants before anything is read or touched.
//
// Format "seiche checkpoint 4" (participant groups). Files of formats 1–3 (one flat layout for
// every solver) are refused with a message: their runs are finished with the seiche that wrote
// them.
#include <filesystem>
#include <string>
#include <vector>

#include "io/checkpoint_file.hpp"

namespace seiche::app {

struct Envelope {
  std::string resolved_case;              // the resolved TOML of the run that wrote it
  std::string input_files;                // app::input_file_digest() of that run
  std::vector<std::string> participants;  // their names, in the loop's order
  std::string version;                    // seiche version and git hash (code_version())
};

// "0.1.0 (git abc1234)": the code that writes a checkpoint (compared on restart).
std::string code_version();

void write_envelope(io::CheckpointWriter& w, const Envelope& e);
// Throws InputError for a file that is not a checkpoint of this format.
Envelope read_envelope(const io::CheckpointReader& r);

}  // namespace seiche::app
