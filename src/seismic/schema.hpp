#pragma once
// The top-level [[ground_motion]] section of the case-file schema (one table per component;
// ground_motion_input.hpp reads it).
#include "config/schema.hpp"

namespace seiche::seismic {

config::Section ground_motion_section();

// The names of `type` and of `after_end`.
inline constexpr const char* motion_type_names[] = {"record", "harmonic", "sine_sweep", "ricker"};

}  // namespace seiche::seismic
