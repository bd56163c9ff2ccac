#include "fem/case_names.hpp"

namespace seiche::fem {

const core::NameTable<MeshType>& mesh_types() {
  static const core::NameTable<MeshType> table("mesh type", {{"rectangle", MeshType::rectangle},
                                                             {"cylinder", MeshType::cylinder},
                                                             {"sphere", MeshType::sphere},
                                                             {"box", MeshType::box},
                                                             {"gmsh", MeshType::gmsh}});
  return table;
}

const core::NameTable<AddedMassType>& added_mass_types() {
  static const core::NameTable<AddedMassType> table("added mass type",
                                                    {{"westergaard", AddedMassType::westergaard}});
  return table;
}

const core::NameTable<RectanglePlane>& rectangle_planes() {
  static const core::NameTable<RectanglePlane> table(
      "rectangle plane",
      {{"xy", RectanglePlane::xy}, {"yz", RectanglePlane::yz}, {"zx", RectanglePlane::zx}});
  return table;
}

const core::NameTable<LoadType>& load_types() {
  static const core::NameTable<LoadType> table("load type", {{"nodal_force", LoadType::nodal_force},
                                                             {"pressure", LoadType::pressure},
                                                             {"traction", LoadType::traction},
                                                             {"hydrostatic", LoadType::hydrostatic},
                                                             {"gravity", LoadType::gravity}});
  return table;
}

const core::NameTable<LinearSolver::Type>& linear_solvers() {
  static const core::NameTable<LinearSolver::Type> table(
      "linear solver",
      {{"cholmod", LinearSolver::Type::cholmod}, {"umfpack", LinearSolver::Type::umfpack}});
  return table;
}

const core::NameTable<int>& brick_integrations() {
  static const core::NameTable<int> table("brick integration", {{"full", 3}, {"reduced", 2}});
  return table;
}

const core::NameTable<PathControl>& path_controls() {
  static const core::NameTable<PathControl> table("path control",
                                                  {{"load", PathControl::load},
                                                   {"displacement", PathControl::displacement},
                                                   {"arc_length", PathControl::arc_length}});
  return table;
}

const core::NameTable<Kinematics>& kinematics_types() {
  static const core::NameTable<Kinematics> table(
      "kinematics", {{"small", Kinematics::small}, {"corotational", Kinematics::corotational}});
  return table;
}

const core::NameTable<Dof>& dof_names() {
  static const core::NameTable<Dof> table("DOF", {{"ux", Dof::ux},
                                                  {"uy", Dof::uy},
                                                  {"uz", Dof::uz},
                                                  {"rx", Dof::rx},
                                                  {"ry", Dof::ry},
                                                  {"rz", Dof::rz}});
  return table;
}

}  // namespace seiche::fem
