#pragma once
// A [structure.materials.NAME] table of a case file read into its law (fem/materials/material.hpp):
// the law named by `type` (materials/registry.cpp) with its parameters, the keys of other laws
// refused, the cross-key checks made (a tangent modulus below E, a hardening curve that does not
// soften, concrete's strengths and strains in order) and a modulus that looks like MPa warned.
#include "config/table_view.hpp"
#include "fem/materials/material.hpp"

namespace seiche::fem {

// Throws core::InputError at the offending key.
Material read_material(const config::TableView& table);

}  // namespace seiche::fem
