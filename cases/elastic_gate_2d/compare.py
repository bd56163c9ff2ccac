#!/usr/bin/env python3
"""The free end of the elastic gate (cases/elastic_gate_2d) against Antoci et al. (2007).

Usage: compare.py LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--plot OUT.png] [--check]

Reads each run's structure_nodes.csv (the probe set "free_end": ux_1 = dx, uz_1 = dy, the gate's
free end moving right and up) and prints the peak dx and dy with their times, the experiment's
and the numerical references' peaks (data/, README.md), and each run's mean |difference| from
the experiment's samples over the times the run covers.

--check: exit 1 unless, for every run, the peak dx lies within 15% of the experiment's
(0.0464 m) and its time within 15% of the numerical references' mean peak time (0.117 s; the
experiment's 0.16 s is met by none of them: README.md), and the peak dy lies within 15% of the
references' mean peak dy (0.0139 m; the experiment's 0.0171 m is 15-30% above all of them).
"""
import csv
import sys
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parent / "data"
EXPERIMENT = "antoci2007_experiment"
PEERS = {
    "Yang 2012 SPH-FEM": "numerical_yang_2012_sph_fem",
    "Khayyer 2018 ISPH-SPH": "numerical_khayyer_2018_isph_sph",
    "Ng 2020 SPH-VCPM": "numerical_ng_2020_sph_vcpm_alpha_1",
}
TOLERANCE = 0.15


def reference(stem, direction):
    rows = list(csv.reader(open(DATA / f"{stem}_free_end_{direction}_displacement.csv")))[1:]
    return np.array([[float(a), float(b)] for a, b in rows])


def peer(stem, direction):
    rows = list(csv.reader(open(DATA / f"{stem}_{direction}_displacement.csv")))[1:]
    return np.array([[float(a), float(b)] for a, b in rows])


def run_series(run_dir):
    rows = list(csv.DictReader(open(Path(run_dir) / "structure_nodes.csv")))
    t = np.array([float(r["t [s]"]) for r in rows])
    return t, np.array([float(r["ux_1 [m]"]) for r in rows]), np.array(
        [float(r["uz_1 [m]"]) for r in rows])


def peak(t, v):
    k = int(np.argmax(v))
    return v[k], t[k]


def mean_difference(t, v, samples):
    inside = samples[(samples[:, 0] >= t[0]) & (samples[:, 0] <= t[-1])]
    if not len(inside):
        return float("nan")
    return float(np.mean(np.abs(np.interp(inside[:, 0], t, v) - inside[:, 1])))


def main(argv):
    plot = argv[argv.index("--plot") + 1] if "--plot" in argv else None
    runs = [a.split("=", 1) for a in argv if "=" in a and not a.startswith("--")]
    if not runs:
        sys.exit(__doc__)
    exp = {d: reference(EXPERIMENT, d) for d in ("horizontal", "vertical")}
    peers = {name: {d: peer(stem, d) for d in ("horizontal", "vertical")}
             for name, stem in PEERS.items()}
    print(f"{'':24s} {'peak dx [m]':>12s} {'at [s]':>8s} {'peak dy [m]':>12s} {'at [s]':>8s}")
    rows = [("experiment", exp)] + list(peers.items())
    for name, series in rows:
        (px, tx), (py, ty) = peak(*series["horizontal"].T), peak(*series["vertical"].T)
        print(f"{name:24s} {px:12.4f} {tx:8.3f} {py:12.4f} {ty:8.3f}")
    peer_time = np.mean([peak(*p["horizontal"].T)[1] for p in peers.values()])
    peer_dy = np.mean([peak(*p["vertical"].T)[0] for p in peers.values()])
    exp_dx = peak(*exp["horizontal"].T)[0]
    failures = []
    for label, run_dir in runs:
        t, dx, dy = run_series(run_dir)
        (px, tx), (py, ty) = peak(t, dx), peak(t, dy)
        print(f"{label:24s} {px:12.4f} {tx:8.3f} {py:12.4f} {ty:8.3f}   "
              f"dx {px / exp_dx - 1:+.1%} of the experiment, at {tx / peer_time - 1:+.1%} of the "
              f"references' {peer_time:.3f} s; dy {py / peer_dy - 1:+.1%} of their "
              f"{peer_dy:.4f} m; "
              f"mean |dx - experiment| {mean_difference(t, dx, exp['horizontal']):.4f} m, "
              f"|dy - experiment| {mean_difference(t, dy, exp['vertical']):.4f} m")
        for what, value, ref in (("peak dx", px, exp_dx), ("peak dx time", tx, peer_time),
                                 ("peak dy", py, peer_dy)):
            if abs(value / ref - 1) > TOLERANCE:
                failures.append(
                    f"{label}: {what} {value:.4g} is {value / ref - 1:+.1%} of {ref:.4g}")
    if plot:
        draw(plot, runs, exp, peers)
    for f in failures:
        print("FAIL", f)
    return 1 if "--check" in argv and failures else 0


def draw(path, runs, exp, peers):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    panels = ((axes[0], "horizontal", 1, "dx"), (axes[1], "vertical", 2, "dy"))
    for ax, direction, column, name in panels:
        ax.plot(*exp[direction].T, "ko", label="experiment (Antoci et al. 2007)")
        for label, series in peers.items():
            ax.plot(*series[direction].T, "--", lw=1, label=label)
        for label, run_dir in runs:
            s = run_series(run_dir)
            ax.plot(s[0], s[column], lw=2, label=f"seiche {label}")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"{name} of the free end [m]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"plot: {path}")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
