#pragma once
// The name tables of the structure's case-file choices (core/name_table.hpp): the schema's
// allowed names (fem/schema.cpp), name -> value for the spec reader (fem/structure_spec.cpp),
// value -> name for messages. The analysis types have theirs in fem/analysis_type.hpp, the
// material laws in fem/materials/registry.cpp, the element kinds in fem/elements/registry.cpp.
#include "core/name_table.hpp"
#include "fem/linear_solver.hpp"
#include "fem/mesh_generators.hpp"
#include "fem/model.hpp"
#include "fem/nonlinear_static.hpp"
#include "fem/structure_response.hpp"

namespace seiche::fem {

// [structure.mesh] type: the shell patches of fem/mesh_generators.hpp, a box of bricks, a Gmsh
// file.
enum class MeshType { rectangle, cylinder, sphere, box, gmsh };
// [[structure.loads]] type.
enum class LoadType { nodal_force, pressure, traction, hydrostatic, gravity };

// [[structure.added_mass]] type (fem/added_mass.hpp).
enum class AddedMassType { westergaard };

const core::NameTable<MeshType>& mesh_types();
const core::NameTable<AddedMassType>& added_mass_types();
// [structure.mesh] plane of a rectangle.
const core::NameTable<RectanglePlane>& rectangle_planes();
const core::NameTable<LoadType>& load_types();
// [structure] linear_solver.
const core::NameTable<LinearSolver::Type>& linear_solvers();
// [structure] brick_integration -> Gauss points per direction (ElementOptions::brick_order).
const core::NameTable<int>& brick_integrations();
// [structure.nonlinear] control and kinematics.
const core::NameTable<PathControl>& path_controls();
const core::NameTable<Kinematics>& kinematics_types();
// The DOFs of a node by name (ux uy uz rx ry rz): support DOF lists, control_dof.
const core::NameTable<Dof>& dof_names();

}  // namespace seiche::fem
