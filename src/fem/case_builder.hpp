#pragma once
// The structure of a case built from its spec (fem/structure_spec.hpp): the Model (mesh generated
// or read, sets added, supports and loads on their sets, materials checked against the elements
// and the analysis) and the analysis settings with the control node found.
#include "fem/model.hpp"
#include "fem/structure_spec.hpp"

namespace seiche::fem {

struct StructureCase {
  Model model;
  AnalysisSpec analysis;
};

// Throws core::InputError (at the key the spec keeps) for what only the built mesh shows.
StructureCase build_structure(const StructureSpec& spec);

}  // namespace seiche::fem
