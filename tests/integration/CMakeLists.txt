# End-to-end tests of the seiche executable (Debian's python3 with python3-vtk9 reads the output).
add_test(NAME cli_end_to_end
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py $<TARGET_FILE:seiche>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_runs)
set_tests_properties(cli_end_to_end PROPERTIES LABELS "integration;python" TIMEOUT 900
                     ENVIRONMENT "OMP_NUM_THREADS=1")

add_test(NAME cli_restart
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.py $<TARGET_FILE:seiche>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/restart_runs)
set_tests_properties(cli_restart PROPERTIES LABELS "integration;python" TIMEOUT 900
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# The one time loop over test participants with known answers (and the checkpoint envelope),
# and a nonlinear transient continued bitwise through the command line.
seiche_add_test(test_time_loop SOURCES test_time_loop.cpp LIBS seiche_app_lib)
add_test(NAME cli_restart_nonlinear
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_restart_nonlinear.py
                 $<TARGET_FILE:seiche> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/restart_nonlinear_runs)
set_tests_properties(cli_restart_nonlinear PROPERTIES LABELS "integration;python" TIMEOUT 600
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# Two participants (a fluid and a structure, not coupled) in the one time loop: each as alone.
add_test(NAME cli_side_by_side
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_side_by_side.py
                 $<TARGET_FILE:seiche> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/side_by_side_runs)
set_tests_properties(cli_side_by_side PROPERTIES LABELS "integration;python" TIMEOUT 600
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# A clean end at any moment: SIGTERM during a long set-up, memory exhausted in set-up and in a
# step (the SEICHE_FAIL_IN_PHASE test hook).
add_test(NAME cli_stop
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_stop.py $<TARGET_FILE:seiche>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/stop_runs)
set_tests_properties(cli_stop PROPERTIES LABELS "integration;python" TIMEOUT 600)

# The run estimates against the real counts, memory and time step, and the limits they set.
add_test(NAME cli_estimates
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_estimates.py
                 $<TARGET_FILE:seiche> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/estimate_runs)
set_tests_properties(cli_estimates PROPERTIES LABELS "integration;python" TIMEOUT 300
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# Coupled fluid-structure runs: a water column on an elastic strip (implicit scheme against the
# analytic deflection, the explicit scheme's added-mass instability), and the coupling's bad
# inputs.
add_test(NAME cli_coupling
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling.py
                 $<TARGET_FILE:seiche> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/coupling_runs)
set_tests_properties(cli_coupling PROPERTIES LABELS "integration;python" TIMEOUT 900
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# The coupled hydrostatic plate in 3D: the clamped square plate's analytic deflection.
add_test(NAME cli_coupling_3d
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_coupling_3d.py
                 $<TARGET_FILE:seiche> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/coupling_3d_runs)
set_tests_properties(cli_coupling_3d PROPERTIES LABELS "integration;python" TIMEOUT 600
                     ENVIRONMENT "OMP_NUM_THREADS=1")

# The elastic gate released by a water column (Antoci et al. 2007), shortened: the free end's
# first peak against the experiment and three published models (large rotations, implicit).
add_test(NAME cli_elastic_gate
         COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_elastic_gate.py
                 $<TARGET_FILE:seiche> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gate_runs)
set_tests_properties(cli_elastic_gate PROPERTIES LABELS "integration;python" TIMEOUT 600
                     ENVIRONMENT "OMP_NUM_THREADS=1")
