#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue 5): builds the `asan`
# preset (g++, -fsanitize=address,undefined, no recovery) and runs `ctest --preset asan`, which sets
# ASAN_OPTIONS=detect_leaks=1 and UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 so that any
# report fails its test. Extra arguments go to ctest.
#
#   SEICHE_SANITIZE=full    (default) every test but the two longest SPH validation runs
#                           (DamBreak2D.MartinMoyceSurgeFront, Hydrostatic.Tank3D: minutes at -O2,
#                           many times that under ASan; the shorter 2D hydrostatic tanks, which
#                           run the same solver, stay in) and tests labelled `slow`;
#   SEICHE_SANITIZE=reduced (what CI runs, to stay inside its time) builds and runs the tests of
#                           core, config, geometry, io, sph and seismic only: not fem, the app or the
#                           end-to-end cli tests, whose libraries are half the sanitizer build
#                           (measured 2026-12-17 on the 2-core CI machine: the fem tests alone
#                           take a 743 s sanitizer build and 300 s of tests, beyond CI's budget;
#                           run SEICHE_SANITIZE=full before a release).
#                           The fuzz stage (scripts/fuzz.sh) still runs the Gmsh and
#                           ground-motion readers under ASan + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh >/dev/null
set_=${SEICHE_SANITIZE:-full}
build_args=()
ctest_args=()
case "$set_" in
  full) ;;
  reduced)
    build_args=(--target test_config test_geometry test_io test_checkpoint write_vtk_samples
                test_sph_kernels test_sph_cell_grid test_sph_hydrostatic test_sph_threads
                test_sph_physics test_sph_robustness test_sph_force_pass test_sph_fluid_participant
                test_sph_mdbc test_sph_wall_setup test_seismic)
    # Unbuilt GoogleTest executables show as TARGET_NOT_BUILT; the cli tests need `seiche`. The
    # preset's exclusions are repeated because -E replaces them.
    ctest_args=(-E '_NOT_BUILT$|^cli_|^(DamBreak2D\.MartinMoyceSurgeFront|Hydrostatic\.Tank3D)$')
    echo "sanitize: reduced set (SEICHE_SANITIZE=reduced): fem, app and cli tests left out"
    ;;
  *) echo "sanitize: SEICHE_SANITIZE must be full or reduced, not $set_" >&2; exit 1 ;;
esac
start=$(date +%s)
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$(nproc)" "${build_args[@]}"
built=$(date +%s)
echo "sanitize: asan build took $(( built - start )) s"
rc=0
ctest --preset asan -j "$(nproc)" --timeout 900 "${ctest_args[@]}" "$@" || rc=$?
echo "sanitize ($set_): asan tests took $(( $(date +%s) - built )) s (exit $rc)"
exit "$rc"
