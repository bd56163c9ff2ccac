#!/usr/bin/env python3
"""Sloshing in the rigid 3D tank of cases/sloshing_3d against linear potential theory.

Usage: compare.py [forced=RUN] [wide=RUN] [free=RUN] [sweep=RUN] [--plot OUT.png]
(wide: a run of case_wide.toml, the 0.6 m wide tank)

The tank is Lx = 1 m by Ly = 0.5 m with water h = 0.5 m deep; the ground acceleration has an x and
a y component (README.md "Linear theory"). Linear theory (Faltinsen & Timokha 2009, Sloshing,
§4.3 and §5.4): a horizontal ground acceleration forces only the modes cos(m pi x / Lx) (odd m)
through a_x and cos(n pi y / Ly) (odd n) through a_y, each as in a 2D tank of that length, so the
elevation is the sum of two 2D solutions (cases/sloshing_2d/compare.py, linear_elevation):

    eta(x, y, t) = eta_2D(x, t; Lx, a_x) + eta_2D(y, t; Ly, a_y).

- forced (case.toml): the wave height (highest crest to deepest trough, before the run's last
  0.2 s) at every gauge against the superposition for the same a_g(t); 10%.
- free (free.toml): the frequencies of free sloshing after t = 2.5 s, of the x-antisymmetric
  elevation of the gauges on y = Ly/2 (the (1, 0) mode; no (0, n) mode there) against w10 and of
  the y-antisymmetric elevation of the gauges on x = Lx/2 against w01; 2% each.
- sweep (sweep.toml): the peaks of the transfer functions |FFT(eta)| / |FFT(a)| of the same two
  elevations against a_x and a_y, over 0.6-1.1 Hz (w10) and 1.0-1.5 Hz (w01); 3% each.

Prints each figure and exits 1 when one is outside its tolerance.
tests/integration/check_sloshing_3d.py imports these functions for its shortened runs.
"""
import csv
import importlib.util
import math
import sys
import tomllib
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
DATA = HERE / "data"


def _load_2d():
    """cases/sloshing_2d/compare.py under its own module name (this file is compare.py too)."""
    spec = importlib.util.spec_from_file_location("sloshing_2d_compare",
                                                  HERE.parent / "sloshing_2d" / "compare.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


S2 = _load_2d()
LX, LY, H, G = 1.0, 0.5, 0.5, S2.G  # tank length, width, still-water depth [m], |g| of the case
# (x, y) of the surface gauges (probes_surface.csv columns 1-6): two on y = Ly/2 0.05 m from the
# x walls, two on x = Lx/2 0.05 m from the y walls, two in opposite corners.
GAUGES = ((0.05, 0.25), (0.95, 0.25), (0.5, 0.05), (0.5, 0.45), (0.05, 0.05), (0.95, 0.45))
# Pairs of gauges symmetric about the tank's centre axis (x, y) -> (Lx - x, Ly - y): half their
# difference is the odd part of the elevation, all of linear theory's and none of the second
# order's (README.md "Measures").
PAIRS = (("x", (0, 1)), ("y", (2, 3)), ("corners", (4, 5)))
# The two antisymmetric elevations: gauge columns, the mode they see, its sweep band [Hz].
MODES = (("x", (0, 1), (1, 0), (0.6, 1.1)), ("y", (2, 3), (0, 1), (1.0, 1.5)))


def omega(m, n):
    """Linear sloshing frequency of mode (m, n), cos(m pi x / Lx) cos(n pi y / Ly), of a 3D
    rectangular tank: w_mn^2 = g k tanh(k h), k^2 = (m pi / Lx)^2 + (n pi / Ly)^2 (Faltinsen &
    Timokha 2009, Sloshing, §4.3.1)."""
    k = math.hypot(m * math.pi / LX, n * math.pi / LY)
    return math.sqrt(G * k * math.tanh(k * H))


def tabulated_omega(m, n):
    """w_m0 or w_0n of this tank from data/linear_sloshing_natural_frequencies.csv (the 1 m tank,
    h = 0.5 m): the mode (m, 0) is its mode m, and (0, n) of this 0.5 m wide tank its mode 2n
    (k = n pi / 0.5 = 2n pi / 1; README.md "Data provenance")."""
    assert (m == 0 or n == 0) and LX == 2 * LY
    mode = m if n == 0 else 2 * n
    with open(DATA / "linear_sloshing_natural_frequencies.csv") as f:
        for row in csv.DictReader(f):
            if int(row["mode_n"]) == mode and float(row["L_m"]) == LX and float(row["h_m"]) == H:
                return float(row["omega_rad_s"])
    raise KeyError((m, n))


def ground_acceleration(run):
    """t and the x and y ground accelerations of a run: the components of ground_motion.csv along
    their directions (resolved.toml, normalised as the solver does)."""
    with open(Path(run) / "resolved.toml", "rb") as f:
        components = tomllib.load(f)["ground_motion"]
    _, gm = S2.table(Path(run) / "ground_motion.csv")
    a = np.zeros((len(gm), 3))
    for k, component in enumerate(components):
        d = np.array(component["direction"], dtype=float)
        a += np.outer(gm[:, 1 + 3 * k], d / np.linalg.norm(d))
    return gm[:, 0], a[:, 0], a[:, 1]


def tank(run):
    """The width Ly of the run's tank and its surface gauges (x, y), from resolved.toml: case.toml's
    Ly = 0.5 m and GAUGES, or case_wide.toml's 0.6 m and its gauges."""
    with open(Path(run) / "resolved.toml", "rb") as f:
        case = tomllib.load(f)
    block = case["fluid"]["blocks"][0]
    return block["max"][1] - block["min"][1], [tuple(g) for g in case["probes"]["surface"]]


def linear_elevation(x, y, t, ax, ay, width=LY):
    """The linear elevation at (x, y) for the ground acceleration (ax, ay)(t): the superposition
    of the 2D modal solutions along x (length Lx) and along y (length Ly), README.md eq. (3)."""
    return (S2.linear_elevation(x, t, ax, length=LX, depth=H)
            + S2.linear_elevation(y, t, ay, length=width, depth=H))


def elevations(run):
    """t and the elevations above the t = 0 level at the gauges (columns)."""
    _, s = S2.table(Path(run) / "probes_surface.csv")
    return s[:, 0], s[:, 1:] - s[0, 1:]


def linear_elevations(run):
    """The linear elevations at the gauges for the run's own ground motion, at its probe rows."""
    t, _ = elevations(run)
    tg, ax, ay = ground_acceleration(run)
    n = len(t)
    width, gauges = tank(run)
    return np.column_stack([linear_elevation(x, y, tg[:n], ax[:n], ay[:n], width)
                            for x, y in gauges])


def antisymmetric(eta, columns):
    """Half the difference of two gauges facing each other: the odd modes of that direction."""
    return 0.5 * (eta[:, columns[0]] - eta[:, columns[1]])


def wave_heights(run):
    """[(pair, SPH height, linear height, SPH crest time, linear crest time)] of a forced run, for
    the antisymmetric elevation of each pair of facing gauges (PAIRS)."""
    t, eta = elevations(run)
    lin = linear_elevations(run)
    window = t <= t[-1] - 0.2
    out = []
    for name, columns in PAIRS:
        sph, ref = antisymmetric(eta, columns)[window], antisymmetric(lin, columns)[window]
        out.append((name, np.ptp(sph), np.ptp(ref), t[window][np.argmax(sph)],
                    t[window][np.argmax(ref)]))
    return out


def gauge_heights(run):
    """[(gauge, SPH height, linear height)] at each gauge alone (README.md: the second order)."""
    t, eta = elevations(run)
    lin = linear_elevations(run)
    window = t <= t[-1] - 0.2
    return [(g, np.ptp(eta[window, i]), np.ptp(lin[window, i]))
            for i, g in enumerate(tank(run)[1])]


def free_frequencies(run, after=2.5):
    """{direction: angular frequency of its antisymmetric elevation after t = `after`}."""
    t, eta = elevations(run)
    late = t >= after
    out = {}
    for name, columns, _, _ in MODES:
        y = antisymmetric(eta, columns)[late]
        out[name] = 2 * math.pi / S2.zero_crossing_period(t[late], y - y.mean())
    return out


def transfer_peaks(run):
    """{direction: (SPH transfer peak, linear theory's under the same sweep)} [rad/s]."""
    t, eta = elevations(run)
    lin = linear_elevations(run)
    _, ax, ay = ground_acceleration(run)
    out = {}
    for (name, columns, _, (lo, hi)), a in zip(MODES, (ax[: len(t)], ay[: len(t)])):
        out[name] = tuple(S2.spectrum_peak(t, antisymmetric(e, columns), a, lo, hi)
                          for e in (eta, lin))
    return out


def check_table():
    """w10 and w01 from the formula against the tabulated ones."""
    ok = True
    for _, _, (m, n), _ in MODES:
        w, wt = omega(m, n), tabulated_omega(m, n)
        ok &= abs(w / wt - 1) < 1e-8
        print(f"w{m}{n} = {w:.6f} rad/s (tabulated {wt:.6f})")
    return ok


def plot(runs, out):
    """The odd part of each gauge pair (the measures'), SPH against linear theory, per run."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(runs), len(PAIRS), figsize=(14, 3.0 * len(runs)), squeeze=False)
    for row, (key, run) in zip(axes, runs.items()):
        t, eta = elevations(run)
        lin = linear_elevations(run)
        for ax, (name, columns) in zip(row, PAIRS):
            ax.plot(t, antisymmetric(eta, columns), label="SPH")
            ax.plot(t, antisymmetric(lin, columns), "--", label="linear theory (inviscid)")
            a, b = (tank(run)[1][i] for i in columns)
            ax.set_title(f"{key}: ({a[0]}, {a[1]}) - ({b[0]}, {b[1]}) m, half the difference",
                         fontsize=9)
            ax.set_xlabel("t [s]")
            ax.set_ylabel("elevation [m]")
        row[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=70)


def main():
    runs = dict(arg.split("=", 1) for arg in sys.argv[1:] if "=" in arg)
    ok = check_table()
    for key in [k for k in ("forced", "wide") if k in runs]:
        for name, h, hl, tc, tl in wave_heights(runs[key]):
            rel = h / hl - 1
            ok &= abs(rel) < 0.10
            print(f"{key}: wave height of the {name} pair's odd part: {h:.4f} m, linear "
                  f"{hl:.4f} m ({100 * rel:+.1f}%; 10%), highest crest at {tc:.2f} s (linear "
                  f"{tl:.2f} s)")
        for g, h, hl in gauge_heights(runs[key]):
            print(f"  (gauge {g} m alone: {h:.4f} m, linear {hl:.4f} m, {100 * (h / hl - 1):+.1f}%)")
    if "free" in runs:
        for name, w in free_frequencies(runs["free"]).items():
            (m, n), = [mode for key, _, mode, _ in MODES if key == name]
            ref = omega(m, n)
            ok &= abs(w / ref - 1) < 0.02
            print(f"free ({name}): {w:.4f} rad/s vs w{m}{n} = {ref:.4f} rad/s "
                  f"({100 * (w / ref - 1):+.2f}%; 2%)")
    if "sweep" in runs:
        for name, (w, w_lin) in transfer_peaks(runs["sweep"]).items():
            (m, n), = [mode for key, _, mode, _ in MODES if key == name]
            ref = omega(m, n)
            ok &= abs(w / ref - 1) < 0.03
            print(f"sweep ({name}): transfer function peak {w:.4f} rad/s vs w{m}{n} = {ref:.4f} "
                  f"rad/s ({100 * (w / ref - 1):+.2f}%; 3%); linear theory's own {w_lin:.4f} "
                  f"rad/s ({100 * (w_lin / ref - 1):+.2f}%)")
    if "--plot" in sys.argv:
        plot(runs, sys.argv[sys.argv.index("--plot") + 1])
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
