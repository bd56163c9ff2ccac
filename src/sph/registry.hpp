#pragma once
// Names of the physics variants selectable from the case file, one registry per family
// (docs/architecture.md "Registries"), all registered explicitly in registry.cpp.
#include <string>
#include <vector>

#include "core/name_table.hpp"
#include "sph/params.hpp"
#include "sph/probes.hpp"

namespace seiche::sph {

const std::vector<std::string>& kernel_names();

// One name table per family of enum-valued choices (core/name_table.hpp): the schema's names,
// name -> value for the readers (an unknown name lists the valid ones), value -> name for the log.
const core::NameTable<ViscosityModel>& viscosity_models();
const core::NameTable<Turbulence>& turbulence_models();
const core::NameTable<DiffusionModel>& diffusion_models();
const core::NameTable<IntegratorType>& integrators();
const core::NameTable<BoundaryCondition>& boundary_conditions();
const core::NameTable<SurfaceMode>& surface_modes();

}  // namespace seiche::sph
