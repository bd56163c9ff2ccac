#pragma once
// [[structure.ground_motion]] of a case: each record read (seismic/record_reader.hpp), scaled,
// baseline-corrected, shifted to its start time and logged with its peaks, as a GroundMotion of
// the model (theory-fem.md §16); read with the rest of the structure's spec
// (fem/structure_spec.hpp).
#include <filesystem>
#include <vector>

#include "config/table_view.hpp"
#include "fem/model.hpp"
#include "fem/structure_spec.hpp"
#include "seismic/ground_motion.hpp"

namespace seiche::fem {

// The ground motions of the [structure] table `s`; files resolve against `case_dir`.
// InputError (at the table) when the analysis is not `time_stepping` or a record is broken.
std::vector<GroundMotion> read_ground_motions(const config::TableView& s,
                                              const std::filesystem::path& case_dir,
                                              bool time_stepping);

// InputError (at the first [[structure.ground_motion]]) when the case has both forms: one
// excitation drives every participant.
void refuse_two_ground_motions(const config::TableView& root);

// The case's top-level [[ground_motion]] (seismic/ground_motion_input.hpp) as the structure's
// components, into spec.ground_motions: a record's (ramped) samples as they are, an analytic
// motion sampled every min(dt / 2, 1 / (100 f_max)) to [run] t_end + dt (linear between
// samples: a relative error below (pi / 100)^2 / 2 = 5e-4 of the amplitude). InputError when the
// structural analysis is not a transient; warns when dt is longer than 1 / (20 f_max) of an
// analytic motion.
void use_case_ground_motion(const seismic::GroundMotion& ground, const config::TableView& root,
                            StructureSpec& spec);

// Warns when the analysis's time step dt is longer than a record's sample interval.
void warn_coarse_steps(double dt, const std::vector<GroundMotion>& motions);

}  // namespace seiche::fem
