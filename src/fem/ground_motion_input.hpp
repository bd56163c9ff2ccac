#pragma once
// [[structure.ground_motion]] of a case: each record read (seismic/record_reader.hpp), scaled,
// baseline-corrected, shifted to its start time and logged with its peaks, as a GroundMotion of
// the model (theory-fem.md §16).
#include <filesystem>

#include "config/table_view.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

// Adds the ground motions of the [structure] table `s` to `m`; files resolve against `case_dir`.
// InputError (at the table) when the analysis is not `time_stepping` or a record is broken.
void add_ground_motions(const config::TableView& s, const std::filesystem::path& case_dir,
                        bool time_stepping, Model& m);

// Warns when the analysis's time step dt is longer than a record's sample interval.
void warn_coarse_steps(double dt, const Model& m);

}  // namespace seiche::fem
