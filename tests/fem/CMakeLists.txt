# Structural FEM tests. Verification tests state their reference and tolerance in the source.
seiche_add_test(test_fem_elements SOURCES test_shape_functions.cpp test_shell_element.cpp
                test_hex_element.cpp LIBS seiche_fem)
seiche_add_test(test_fem_shells SOURCES test_shell_verification.cpp LIBS seiche_fem)
seiche_add_test(test_fem_bricks SOURCES test_brick_verification.cpp test_assembly.cpp test_surface.cpp
                test_face_quadrature.cpp
                test_gmsh_bricks.cpp LIBS seiche_fem)
seiche_add_test(test_fem_loads SOURCES test_hydrostatic_load.cpp test_added_mass.cpp LIBS seiche_fem)
seiche_add_test(test_fem_dynamics SOURCES test_dynamics.cpp test_ground_motion.cpp
                test_modal_participation.cpp LIBS seiche_fem)
seiche_add_test(test_fem_output SOURCES test_output.cpp LIBS seiche_fem)
target_compile_definitions(test_fem_output PRIVATE SEICHE_PYTHON="${SEICHE_PYTHON}")
seiche_add_test(test_fem_run SOURCES test_structure_run.cpp test_node_sets.cpp
                test_ground_motion_input.cpp LIBS seiche_app_lib seiche_fem)
seiche_add_test(test_fem_structure_solver SOURCES test_structure_solver.cpp test_case_names.cpp
                test_structure_checkpoint.cpp LIBS seiche_fem seiche_casefile)
seiche_add_test(test_fem_j2_material SOURCES test_j2_material.cpp LIBS seiche_fem)
seiche_add_test(test_fem_concrete_material SOURCES test_concrete_material.cpp LIBS seiche_fem)
seiche_add_test(test_fem_corotational SOURCES test_corotational.cpp LIBS seiche_fem)
seiche_add_test(test_fem_nonlinear_static SOURCES test_nonlinear_static.cpp LIBS seiche_fem)
seiche_add_test(test_fem_nonlinear_transient SOURCES test_nonlinear_transient.cpp LIBS seiche_fem)
seiche_add_test(test_fem_large_rotation SOURCES test_large_rotation.cpp LIBS seiche_fem)
seiche_add_test(test_fem_structure_estimate SOURCES test_structure_estimate.cpp LIBS seiche_fem)
seiche_add_test(test_fem_corotational_dynamics SOURCES test_corotational_dynamics.cpp LIBS seiche_fem)
