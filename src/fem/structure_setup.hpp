#pragma once
// What the drivers of the structural analyses (fem/analyses/) and their outputs work on: the
// model, its analysis settings, the DOF numbering, the assembler and the output folder, owned
// by fem::StructureSolver (fem/structure_solver.hpp).
#include <filesystem>

#include "fem/assembly.hpp"
#include "fem/case_builder.hpp"
#include "fem/dof_map.hpp"
#include "fem/model.hpp"

namespace seiche::fem {

struct StructureSetup {
  const Model& model;
  const AnalysisSpec& analysis;
  const DofMap& dofs;
  const Assembler& assembler;
  std::filesystem::path out_dir;
};

}  // namespace seiche::fem
