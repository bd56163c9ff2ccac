# seiche::fem — structural FEM solver (shells, bricks, statics, modes, dynamics) and its
# participant of the one time loop (structure_solver.hpp). Never links sph.
find_path(SEICHE_CHOLMOD_INCLUDE cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(SEICHE_CHOLMOD_LIB cholmod REQUIRED)
find_library(SEICHE_UMFPACK_LIB umfpack REQUIRED)
find_library(SEICHE_SSCONFIG_LIB suitesparseconfig REQUIRED)
find_path(SEICHE_SPECTRA_INCLUDE Spectra/SymGEigsShiftSolver.h REQUIRED)

add_library(seiche_fem
  shape_functions.cpp
  elements/shell_assumed_strain.cpp
  elements/hex_solid.cpp
  elements/registry.cpp
  materials/linear_elastic.cpp
  materials/j2_plasticity.cpp
  materials/concrete_smeared_crack.cpp
  materials/rebar_layer.cpp
  materials/registry.cpp
  mesh.cpp
  mesh_generators.cpp
  model.cpp
  element_family.cpp
  element_kernels.cpp
  assembly.cpp
  linear_solver.cpp
  static_analysis.cpp
  structure_response.cpp
  newton.cpp
  nonlinear_static.cpp
  nonlinear_transient.cpp
  material_state.cpp
  modal.cpp
  transient.cpp
  external_loads.cpp
  analysis_type.cpp
  structure_diagnostics.cpp
  structure_outputs.cpp
  structure_checkpoint.cpp
  analyses/newmark_analysis.cpp
  analyses/linear_transient.cpp
  analyses/nonlinear_transient_analysis.cpp
  analyses/static_path.cpp
  analyses/one_shot_analyses.cpp
  structure_solver.cpp
  ground_motion_input.cpp
  output.cpp
  schema.cpp
  gmsh_reader.cpp
  case_names.cpp
  material_reader.cpp
  structure_spec.cpp
  structure_estimate.cpp
  case_builder.cpp
  surface.cpp
  face_quadrature.cpp
  hydrostatic_load.cpp
  added_mass.cpp
  corotational.cpp)
target_include_directories(seiche_fem SYSTEM PUBLIC ${SEICHE_CHOLMOD_INCLUDE} ${SEICHE_SPECTRA_INCLUDE})
target_link_libraries(seiche_fem PUBLIC seiche_core seiche_config seiche_io seiche_run seiche_seismic
                      ${SEICHE_CHOLMOD_LIB} ${SEICHE_UMFPACK_LIB} ${SEICHE_SSCONFIG_LIB}
                      PRIVATE seiche_warnings)
