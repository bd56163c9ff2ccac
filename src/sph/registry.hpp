#pragma once
// Names of the physics variants selectable from the case file, one registry per family
// (docs/architecture.md "Registries"), all registered explicitly in registry.cpp.
#include <string>
#include <vector>

#include "sph/params.hpp"

namespace seiche::sph {

const std::vector<std::string>& kernel_names();
const std::vector<std::string>& viscosity_names();
const std::vector<std::string>& diffusion_names();
const std::vector<std::string>& integrator_names();
// The time integrators: one table of names and values (registry.cpp), read both ways. Throws
// std::invalid_argument listing the valid names for an unknown one.
IntegratorType integrator_from_name(const std::string& name);
const std::string& name_of(IntegratorType integrator);

// The boundary conditions: one table of names and values (registry.cpp), read both ways.
const std::vector<std::string>& boundary_condition_names();
// Throws std::invalid_argument listing the valid names for an unknown one.
BoundaryCondition boundary_condition_from_name(const std::string& name);
const std::string& name_of(BoundaryCondition condition);

}  // namespace seiche::sph
