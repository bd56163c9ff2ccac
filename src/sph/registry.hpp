#pragma once
// Names of the physics variants selectable from the case file, one registry per family
// (docs/architecture.md "Registries"), all registered explicitly in registry.cpp.
#include <string>
#include <vector>

namespace seiche::sph {

const std::vector<std::string>& kernel_names();
const std::vector<std::string>& viscosity_names();
const std::vector<std::string>& diffusion_names();
const std::vector<std::string>& integrator_names();

}  // namespace seiche::sph
