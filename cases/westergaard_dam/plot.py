#!/usr/bin/env python3
"""The hydrodynamic base shear of cases/westergaard_dam: (total reaction - own inertia) against
Westergaard's 7/12 rho H^2 b a_g(t), from a run's structure_energy.csv and ground_motion.csv.

    plot.py RUN_DIR [PNG]     (default PNG: base_shear.png beside this script)

Prints the peaks; the figures of README.md come from it."""
import csv
import sys
from pathlib import Path

import numpy as np

RHO, H, B = 1000.0, 0.5, 1.0          # water density, depth, dam width (case.toml)
OWN = 2400.0 * 0.1 * B * H            # the column's own mass [kg]
ADDED = 7.0 / 12.0 * RHO * H * H * B  # Westergaard's total added mass [kg]


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def histories(run):
    """t, a_g, total base shear, hydrodynamic base shear (total - own inertia m_s a_g)."""
    head, energy = table(Path(run) / "structure_energy.csv")
    _, ground = table(Path(run) / "ground_motion.csv")
    t = energy[:, 0]
    shear = energy[:, head.index("reaction Fx [N]")]
    ag = np.interp(t, ground[:, 0], ground[:, 1])
    return t, ag, shear, shear - OWN * ag


def main():
    run = Path(sys.argv[1])
    png = Path(sys.argv[2]) if len(sys.argv) > 2 else Path(__file__).with_name("base_shear.png")
    t, ag, shear, hydro = histories(run)
    k = np.argmax(np.abs(hydro))
    print(f"max |a_g| = {np.abs(ag).max():.6g} m/s^2 at t = {t[np.argmax(np.abs(ag))]:.3f} s")
    print(f"peak total base shear {np.abs(shear).max():.6g} N")
    print(f"peak hydrodynamic base shear {abs(hydro[k]):.6g} N at t = {t[k]:.3f} s; "
          f"7/12 rho H^2 b max|a_g| = {ADDED * np.abs(ag).max():.6g} N")
    print(f"max |hydro - 7/12 rho H^2 b a_g| = {np.abs(hydro - ADDED * ag).max():.3g} N")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(t, ag, color="k", lw=0.8)
    ax[0].set_ylabel("a_g [m/s²]")
    ax[0].set_title("El Centro 1940 N-S, rigid dam H = 0.5 m, b = 1 m, Westergaard added mass")
    ax[1].plot(t, shear, lw=0.8, label="total base shear (reaction Fx)")
    ax[1].plot(t, hydro, lw=1.2, label="hydrodynamic = total − own inertia m_s a_g")
    ax[1].plot(t, ADDED * ag, "k--", lw=0.8, label="7/12 ρ H² b a_g(t)")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("base shear [N]")
    ax[1].legend(loc="lower right", fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
