#!/usr/bin/env python3
"""A coupled case under the case's ground motion: the structure solved relative to the ground,
the fluid in the tank frame (docs/theory-coupling.md "Ground motion").

A 2D tank under a harmonic ground acceleration (tests/integration/coupled_cases/
ground_rigid_wall.toml) and the same tank with its right wall replaced by a stiff clamped shell
coupled to the fluid (ground_stiff_wall.toml). Were the interface moved by the structure's
absolute displacement, or the structure not loaded by -M i a_g, the stiff wall would sweep
through the water with the ground (11 mm, one dp) and the pressures would differ by their whole
hydrodynamic part. Checked over the first second (after it the free surface's round-off-level
differences grow chaotically):
1. the wall pressure probes on both walls agree within 1% of their range (measured 0.16 Pa of
   658 Pa), and the motion is felt (the range of the lowest probe above 200 Pa);
2. the stiff wall moves less than 1e-3 dp per coupling step relative to the ground;
3. the supports' reaction balances the fluid's force and the wall's inertia in the ground's
   acceleration, R_x + F_x - M a_g = 0 (docs/theory-coupling.md), within 1% of the peak force
   (measured 0.66%: the force is the coupling step's mean, the reaction its end value; without
   -M i a_g on the structure the residual would be M a_g, 20%);
4. the supports' moment about the origin at t = 0 (the wall at rest under the still water, the
   equilibrium start) is the hydrostatic overturning moment rho g h^3 b / 6 (0.523 N m) within 5%,
   and its arm My / Fx the centre of pressure h/3 within 5% (measured -1.5% and +2.8%: the
   boundary particles' forces, as the hydrostatic strip's, docs/theory-coupling.md).

    check_coupled_ground_motion.py SEICHE SOURCE_DIR WORK_DIR
"""
import csv
import subprocess
import sys
from pathlib import Path

import numpy as np

WALL_MASS = 0.3 * 0.04 * 0.02 * 7850.0  # height x width x thickness x rho of ground_stiff_wall


def check(ok, message):
    if not ok:
        sys.exit("FAILED: " + message)
    print("ok:", message)


def run(seiche, case, out):
    r = subprocess.run([seiche, "run", str(case), "-o", str(out), "--overwrite", "--threads", "1",
                        "--quiet"], capture_output=True, text=True, timeout=600)
    check(r.returncode == 0, f"{case.name} runs (exit {r.returncode}: {r.stderr[-800:]})")


def table(path):
    with path.open() as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def same_wall_pressure(rigid, stiff):
    names, p_rigid = table(rigid / "probes_wall.csv")
    _, p_stiff = table(stiff / "probes_wall.csv")
    check(p_rigid.shape == p_stiff.shape, f"both runs write {p_rigid.shape[0]} probe rows")
    for j in range(1, len(names)):
        spread = np.ptp(p_rigid[:, j])
        diff = np.abs(p_rigid[:, j] - p_stiff[:, j]).max()
        check(diff <= 0.01 * spread,
              f"{names[j]}: coupled stiff wall {diff:.2f} Pa from the rigid wall (range "
              f"{spread:.0f} Pa, tolerance 1%)")
    check(np.ptp(p_rigid[:, 1]) > 200.0,
          f"the ground motion is felt: lowest probe's range {np.ptp(p_rigid[:, 1]):.0f} Pa > 200")


def stiff_wall_balance(stiff):
    cn, coupling = table(stiff / "coupling.csv")
    en, energy = table(stiff / "structure_energy.csv")
    step = coupling[:, cn.index("step_displacement/dp")].max()
    check(step < 1e-3, f"the stiff wall moves at most {step:.2e} dp per coupling step")
    force = coupling[:, cn.index("Fx [N]")]
    residual = (energy[:, en.index("reaction Fx [N]")] + force
                - WALL_MASS * energy[:, en.index("ag_x [m/s^2]")])
    worst = np.abs(residual[1:]).max()  # row 0: no coupling step yet
    check(worst <= 0.01 * np.abs(force).max(),
          f"R_x + F_x - M a_g within {worst:.3f} N of 0 (peak force {np.abs(force).max():.2f} N, "
          "tolerance 1%)")


def hydrostatic_moment(stiff):
    en, energy = table(stiff / "structure_energy.csv")
    fx, my = energy[0, en.index("reaction Fx [N]")], energy[0, en.index("reaction My [N m]")]
    depth, width = 0.2, 0.04
    expected = 1000.0 * 9.81 * depth**3 * width / 6.0
    check(abs(-my / expected - 1.0) <= 0.05,
          f"t = 0: base moment {-my:.4f} N m against rho g h^3 b / 6 = {expected:.4f} (5%)")
    check(abs(my / fx / (depth / 3.0) - 1.0) <= 0.05,
          f"t = 0: centre of pressure {my / fx:.4f} m above the base against h/3 (5%)")


def main():
    seiche, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    cases = source / "tests/integration/coupled_cases"
    work.mkdir(parents=True, exist_ok=True)
    run(seiche, cases / "ground_rigid_wall.toml", work / "rigid")
    run(seiche, cases / "ground_stiff_wall.toml", work / "stiff")
    same_wall_pressure(work / "rigid", work / "stiff")
    stiff_wall_balance(work / "stiff")
    hydrostatic_moment(work / "stiff")


if __name__ == "__main__":
    main()
