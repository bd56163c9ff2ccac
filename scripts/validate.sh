#!/usr/bin/env bash
# Slow validation runs (not in CI; an hour or more on 2 cores). Results in runs/validation/.
#  1. 3D dam break in the reference model's box at the paper's resolution (48 662 particles), the
#     full 4 s: no blow-up, no particle through a wall, mass conserved; a picture of frames.
#  2. 2D dam break (Martin & Moyce geometry) at a/dp = 80: the surge-front comparison of
#     tests/sph/test_dambreak_2d.cpp at twice the resolution.
#  3. Lobovsky et al. (2014) H = 300 mm in 2D, H/dp = 60, DBC and mDBC, and H/dp = 120 with DBC:
#     wall pressure at the four sensors and the water levels (cases/lobovsky_2d; a few minutes
#     each on one core, H/dp = 120 about 20 min); the 3D tank at H/dp = 30 (cases/lobovsky_3d,
#     about 25 min on one core).
#  4. The elastic gate of Antoci et al. (2007) coupled (cases/elastic_gate_2d) at dp = 1 mm with
#     E = 12 and 10 MPa: the free end against the experiment and three published models (about
#     15 min each on one core).
#  5. The coupled hydrostatic plate in 3D (cases/coupled_hydrostatic_3d) over 0.5 s.
#  6. Sloshing in a rigid 2D tank under a ground motion (cases/sloshing_2d) at dp = 0.02 m:
#     forced, free and swept through the first mode, and the forced case in the absolute frame,
#     against linear potential theory (compare.py; about 6 min on one core).
#  7. Sloshing in a rigid 3D tank (cases/sloshing_3d) at dp = 1/24 m under an x and a y ground
#     acceleration: forced (0.5 and 0.6 m wide), free and swept through the modes (1, 0) and
#     (0, 1), against linear potential theory (compare.py; about 21 min on one core, the sweep
#     10 of them).
#  8. SPHERIC Test 2 (Kleefsman et al. 2005), the 3D dam break against a box (cases/spheric_test2):
#     the coarse case (dp = 0.04 m) with DBC and mDBC (7.5 and 10 min on one core) and
#     reference.toml (dp = 0.02 m, 147 244 particles, mDBC; about 2 h 40 min on one core, never
#     run to its end yet): pressures on the box and water heights against the MARIN experiment.
#  9. A rigid dam with its reservoir (cases/rigid_dam_2d) at H/dp = 50 (dp = 0.01 m): the 5 Hz
#     harmonic against Chopra (1967) and Westergaard (1933), El Centro in real time and
#     compressed 4 times in time (Froude) against the added mass, and the two El Centro runs at
#     a quarter of their c0 (the reservoir's acoustic resonance inside the record's band; at
#     H/dp = 25). About 45 min on one core.
# 10. The flexible steel tank under El Centro (cases/seismic_tank_2d), coupled, the record's first
#     10 s at the case's dp = 0.05 m and at dp = 0.025 m (H/dp = 60), and the walls alone with
#     Westergaard's added mass, against the tank's mechanical model (about 5 min and 40 min on
#     one core).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
out=runs/validation
mkdir -p "$out"
py=/usr/bin/python3

build/release/seiche run cases/dambreak_3d/reference.toml -o "$out/dambreak_3d_reference" --overwrite
$py scripts/check_run.py "$out/dambreak_3d_reference" 0 0 0 1.2 1.2 1.5
for t in 0.3 0.6 1.0 2.0 4.0; do
  $py scripts/plot_frame.py "$out/dambreak_3d_reference" "$out/dambreak_3d_t$t.png" --time "$t"
done
$py scripts/plot_csv.py "$out/dambreak_3d_reference"

cmake --preset dev >/dev/null
cmake --build --preset dev -j "$(nproc)" --target test_sph_dambreak_2d
SEICHE_DB_A_OVER_DP=80 build/dev/tests/sph/test_sph_dambreak_2d | tee "$out/dambreak_2d_a80.txt"

cmake --build --preset dev -j "$(nproc)" --target validate_lobovsky_2d
for c in dbc mdbc; do
  OMP_NUM_THREADS=1 build/dev/tests/sph/validate_lobovsky_2d "$out/lobovsky_2d_$c.csv" \
    --set fluid.boundary.condition=$c
done
OMP_NUM_THREADS=1 build/dev/tests/sph/validate_lobovsky_2d "$out/lobovsky_2d_dbc_h120.csv" \
  --set fluid.dp=0.0025
$py cases/lobovsky_2d/compare.py DBC="$out/lobovsky_2d_dbc.csv" mDBC="$out/lobovsky_2d_mdbc.csv" \
  DBC_H120="$out/lobovsky_2d_dbc_h120.csv" --plot "$out/lobovsky_2d_sensor2.png" \
  | tee "$out/lobovsky_2d.txt"
build/release/seiche run cases/lobovsky_3d/case.toml -o "$out/lobovsky_3d" --overwrite
$py cases/lobovsky_2d/compare.py 3D="$out/lobovsky_3d" --plot "$out/lobovsky_3d_sensor2.png" \
  | tee "$out/lobovsky_3d.txt"

for E in 12 10; do
  build/release/seiche run cases/elastic_gate_2d/case.toml -o "$out/elastic_gate_E$E" --overwrite \
    --set fluid.dp=0.001 --set structure.materials.rubber.E=${E}.0e6
done
$py cases/elastic_gate_2d/compare.py "E 12 MPa"="$out/elastic_gate_E12" "E 10 MPa"="$out/elastic_gate_E10" \
  --plot "$out/elastic_gate.png" | tee "$out/elastic_gate.txt"

build/release/seiche run cases/coupled_hydrostatic_3d/case.toml -o "$out/coupled_hydrostatic_3d" --overwrite
$py scripts/plot_csv.py "$out/coupled_hydrostatic_3d"

for c in case free sweep; do
  build/release/seiche run cases/sloshing_2d/$c.toml -o "$out/sloshing_2d_$c" --overwrite
done
build/release/seiche run cases/sloshing_2d/case.toml -o "$out/sloshing_2d_absolute" --overwrite \
  --set fluid.frame=absolute
$py cases/sloshing_2d/compare.py forced="$out/sloshing_2d_case" free="$out/sloshing_2d_free" \
  sweep="$out/sloshing_2d_sweep" --plot "$out/sloshing_2d.png" | tee "$out/sloshing_2d.txt"
$py cases/sloshing_2d/compare.py forced="$out/sloshing_2d_absolute" | tee -a "$out/sloshing_2d.txt"

for c in case case_wide free sweep; do
  build/release/seiche run cases/sloshing_3d/$c.toml -o "$out/sloshing_3d_$c" --overwrite
done
$py cases/sloshing_3d/compare.py forced="$out/sloshing_3d_case" wide="$out/sloshing_3d_case_wide" \
  free="$out/sloshing_3d_free" sweep="$out/sloshing_3d_sweep" --plot "$out/sloshing_3d.png" \
  | tee "$out/sloshing_3d.txt"

for c in dbc mdbc; do
  build/release/seiche run cases/spheric_test2/case.toml -o "$out/spheric_test2_$c" --overwrite \
    --set fluid.boundary.condition=$c
done
build/release/seiche run cases/spheric_test2/reference.toml -o "$out/spheric_test2_reference" \
  --overwrite
$py cases/spheric_test2/compare.py DBC="$out/spheric_test2_dbc" mDBC="$out/spheric_test2_mdbc" \
  "dp 0.02"="$out/spheric_test2_reference" --plot "$out/spheric_test2.png" \
  | tee "$out/spheric_test2.txt"

dam=cases/rigid_dam_2d
for c in case elcentro elcentro_scaled; do
  build/release/seiche run $dam/$c.toml -o "$out/rigid_dam_2d_$c" --overwrite --set fluid.dp=0.01
done
build/release/seiche run $dam/elcentro.toml -o "$out/rigid_dam_2d_elcentro_c22" --overwrite \
  --set fluid.c0=22.15
build/release/seiche run $dam/elcentro_scaled.toml -o "$out/rigid_dam_2d_scaled_c80" --overwrite \
  --set fluid.c0=80.0
$py $dam/compare.py harmonic="$out/rigid_dam_2d_case" elcentro="$out/rigid_dam_2d_elcentro" \
  scaled="$out/rigid_dam_2d_elcentro_scaled" elcentro_c22="$out/rigid_dam_2d_elcentro_c22" \
  scaled_c80="$out/rigid_dam_2d_scaled_c80" --plot "$out/rigid_dam_2d.png" \
  | tee "$out/rigid_dam_2d.txt"

tank=cases/seismic_tank_2d
build/release/seiche run $tank/case.toml -o "$out/seismic_tank_2d" --overwrite
build/release/seiche run $tank/case.toml -o "$out/seismic_tank_2d_fine" --overwrite \
  --set fluid.dp=0.025
build/release/seiche run $tank/westergaard.toml -o "$out/seismic_tank_2d_westergaard" --overwrite
for r in seismic_tank_2d seismic_tank_2d_fine; do
  $py $tank/compare.py "$out/$r" --westergaard "$out/seismic_tank_2d_westergaard" \
    --plot "$out/$r.png" | tee "$out/$r.txt"
done
