#pragma once
// The case-file sections of the structural solver: [structure], [structure.mesh] (generators and
// Gmsh import), [structure.materials.NAME], [[structure.supports]], [[structure.loads]],
// [structure.analysis], [structure.damping], [structure.output].
#include <string>
#include <vector>

#include "config/schema.hpp"

namespace seiche::fem {

config::Schema structure_schema();

// A nonlinear static path's [structure.analysis] end_time and output_every when absent (the keys
// have no schema default: a transient refuses them, fem/structure_spec.cpp).
inline constexpr double default_path_end_time = 1.0;
inline constexpr int default_path_output_every = 10;

// Support type names plus "dofs" (explicit DOF list).
std::vector<std::string> with_dofs(std::vector<std::string> names);

}  // namespace seiche::fem
