#pragma once
// The top-level [[ground_motion]] section of the case-file schema (one table per component;
// ground_motion_input.hpp reads it).
#include <vector>

#include "config/schema.hpp"

namespace seiche::seismic {

config::Section ground_motion_section();

// The keys of a recorded ground acceleration's file (file, format, units, columns, dt, scale,
// baseline), shared with the structure-only [[structure.ground_motion]].
std::vector<config::Key> record_file_keys();

// The names of `type` and of `after_end`.
inline constexpr const char* motion_type_names[] = {"record", "harmonic", "sine_sweep", "ricker"};

}  // namespace seiche::seismic
