#pragma once
// [[structure.ground_motion]] of a case: each record read (seismic/record_reader.hpp), scaled,
// baseline-corrected, shifted to its start time and logged with its peaks, as a GroundMotion of
// the model (theory-fem.md §16); read with the rest of the structure's spec
// (fem/structure_spec.hpp).
#include <filesystem>
#include <vector>

#include "config/table_view.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

// The ground motions of the [structure] table `s`; files resolve against `case_dir`.
// InputError (at the table) when the analysis is not `time_stepping` or a record is broken.
std::vector<GroundMotion> read_ground_motions(const config::TableView& s,
                                              const std::filesystem::path& case_dir,
                                              bool time_stepping);

// Warns when the analysis's time step dt is longer than a record's sample interval.
void warn_coarse_steps(double dt, const std::vector<GroundMotion>& motions);

}  // namespace seiche::fem
