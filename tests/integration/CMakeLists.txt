# End-to-end tests of the seiche executable (Debian's python3 with python3-vtk9 reads the output):
# cli_NAME runs SCRIPT with the executable, the source tree and a work folder WORK under the build
# tree, one OpenMP thread unless ANY_THREADS.
function(seiche_cli_test name script work timeout)
  cmake_parse_arguments(arg "ANY_THREADS" "" "" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${SEICHE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:seiche>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${work})
  set_tests_properties(${name} PROPERTIES LABELS "integration;python" TIMEOUT ${timeout})
  if(NOT arg_ANY_THREADS)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
  endif()
endfunction()

seiche_cli_test(cli_end_to_end check_cli.py cli_runs 900)
seiche_cli_test(cli_restart check_restart.py restart_runs 900)

# The one time loop over test participants with known answers (and the checkpoint envelope),
# and a nonlinear transient continued bitwise through the command line.
seiche_add_test(test_time_loop SOURCES test_time_loop.cpp LIBS seiche_app_lib)
seiche_cli_test(cli_restart_nonlinear check_restart_nonlinear.py restart_nonlinear_runs 600)

# Two participants (a fluid and a structure, not coupled) in the one time loop: each as alone.
seiche_cli_test(cli_side_by_side check_side_by_side.py side_by_side_runs 600)

# A clean end at any moment: SIGTERM during a long set-up, during the initial outputs of 2.6M
# particles and during a structure's assembly and CHOLMOD factorisation (each within a second, no
# half frame); a failure at every stop point of the initial outputs; memory exhausted in set-up
# and in a step (the SEICHE_FAIL_IN_PHASE test hook).
seiche_cli_test(cli_stop check_stop.py stop_runs 600 ANY_THREADS)

# The run estimates against the real counts, memory and time step, and the limits they set.
seiche_cli_test(cli_estimates check_estimates.py estimate_runs 300)

# Coupled fluid-structure runs: a water column on an elastic strip (implicit scheme against the
# analytic deflection, the explicit scheme's added-mass instability), and the coupling's bad
# inputs.
seiche_cli_test(cli_coupling check_coupling.py coupling_runs 900)

# A coupled case under a ground motion (the structure relative to the ground, the fluid in the
# tank frame): a stiff coupled wall reads the rigid wall's pressure; the supports' balance.
seiche_cli_test(cli_coupled_ground_motion check_coupled_ground_motion.py coupled_ground_runs 300)

# The flexible steel tank under El Centro (cases/seismic_tank_2d), shortened: the walls' wet mode,
# the impulsive base shear and the wave height against the tank's mechanical model.
seiche_cli_test(cli_seismic_tank check_seismic_tank.py seismic_tank_runs 600)

# The coupled hydrostatic plate in 3D: the clamped square plate's analytic deflection.
seiche_cli_test(cli_coupling_3d check_coupling_3d.py coupling_3d_runs 600)

# The elastic gate released by a water column (Antoci et al. 2007), shortened: the free end's
# first peak against the experiment and three published models (large rotations, implicit).
seiche_cli_test(cli_elastic_gate check_elastic_gate.py gate_runs 600)

# Sloshing in a rigid 2D tank under a ground motion (cases/sloshing_2d, shortened): the wall
# elevation against linear potential theory, the tank and absolute frames against each other,
# free sloshing at the first linear frequency; the ground motion's warnings.
seiche_cli_test(cli_ground_motion check_ground_motion.py ground_motion_runs 300)

# A rigid dam face with Westergaard's added mass under El Centro (cases/westergaard_dam,
# shortened to 2.5 s): the added mass reported by `seiche check`, the hydrodynamic base shear
# against 7/12 rho H^2 b a_g(t).
seiche_cli_test(cli_westergaard_dam check_westergaard_dam.py westergaard_dam_runs 120)

# A rigid dam against its reservoir under a ground motion (cases/rigid_dam_2d, shortened, H/dp =
# 25): the dam-face pressure of a 5 Hz harmonic against Chopra's compressible solution (c = c0)
# and Westergaard's resultant; the base shear under the El Centro record (Froude-scaled window)
# against the added-mass force at its peak.
seiche_cli_test(cli_rigid_dam check_rigid_dam.py rigid_dam_runs 600)

# Sloshing in a rigid 3D tank under an x and a y ground acceleration (cases/sloshing_3d): the
# modes (1, 0) and (0, 1) in free sloshing at their linear frequencies (coarse), the forced
# elevation of the 0.6 m wide tank against the superposition of the two 2D linear solutions;
# about 4 min on one core.
seiche_cli_test(cli_sloshing_3d check_sloshing_3d.py sloshing_3d_runs 1200)

# SPHERIC Test 2 (cases/spheric_test2, the MARIN dam break against a box), shortened (dp = 0.05 m,
# 0.5 s): the wall probes on the box, the water's arrival at x = 1.488 m and the first impact on
# P1 against the experiment.
seiche_cli_test(cli_spheric_test2 check_spheric_test2.py spheric_test2_runs 300)
