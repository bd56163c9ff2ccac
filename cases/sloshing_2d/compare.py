#!/usr/bin/env python3
"""Sloshing in the rigid 2D tank of cases/sloshing_2d against linear potential theory.

Usage: compare.py [forced=RUN] [free=RUN] [sweep=RUN] [--plot OUT.png]

- forced (case.toml): the wave height (highest crest to deepest trough, before the run's last
  0.2 s) of the free surface 0.05 m from each wall against Faltinsen's linear modal solution for
  the same ground acceleration (linear_elevation, from the run's ground_motion.csv); 10%.
- free (free.toml): the frequency of free sloshing after the excitation (upward zero crossings of
  the antisymmetric elevation after t = 2.5 s) against w1^2 = g k tanh(k h), k = pi / L; 2%.
- sweep (sweep.toml): the peak of the transfer function |FFT(eta)| / |FFT(a_g)| of the
  antisymmetric elevation, over 0.6-1.1 Hz, against w1; 3%.

Prints each figure and exits 1 when one is outside its tolerance. The first linear frequencies of
this tank are tabulated in data/ (README.md "Data provenance"); omega() reproduces them.
tests/integration/check_ground_motion.py imports these functions for its shortened runs, and
cases/sloshing_3d/compare.py its linear solution (omega, linear_elevation with the length of
the tank along a_g) and its measures.
"""
import csv
import math
import sys
from pathlib import Path

import numpy as np

L, H, G = 1.0, 0.5, 9.81  # tank length, still-water depth [m] and |g| of the case
GAUGES = (0.05, 0.95)  # x of the surface gauges of the case (probes_surface.csv columns 1, 2)
DATA = Path(__file__).resolve().parent / "data"


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def omega(n, length=L, depth=H):
    """Linear sloshing frequency of mode n of a 2D rectangular tank: w_n^2 = g k_n tanh(k_n h),
    k_n = n pi / L (Faltinsen & Timokha 2009, Sloshing, eq. 4.10); this case's tank by default
    (cases/sloshing_3d/compare.py passes its own lengths)."""
    k = n * math.pi / length
    return math.sqrt(G * k * math.tanh(k * depth))


def tabulated_omega(n):
    """w_n of this tank from data/linear_sloshing_natural_frequencies.csv."""
    with open(DATA / "linear_sloshing_natural_frequencies.csv") as f:
        for row in csv.DictReader(f):
            if int(row["mode_n"]) == n and float(row["L_m"]) == L and float(row["h_m"]) == H:
                return float(row["omega_rad_s"])
    raise KeyError(n)


def linear_elevation(x, t, a, modes=41, length=L, depth=H):
    """Faltinsen's linear modal solution of forced sloshing in a 2D rectangular tank (Faltinsen
    1978, J. Ship Res. 22:193-202; Faltinsen & Timokha 2009 §5.4), in the tank frame x in [0, L]
    (README.md "Linear theory"): eta(x, t) = sum_n beta_n(t) cos(k_n x) with, for odd n (even
    modes are not excited by surge),
        beta_n'' + w_n^2 beta_n = (w_n^2 / g) (4 L / (n^2 pi^2)) a_g(t),
    from rest. Each modal equation is solved exactly for a_g linear between the samples (Nigam &
    Jennings 1969). A steady a_g = A sin(w t) gives
        beta_n = (4 L A / (n^2 pi^2 g)) w_n^2 / (w_n^2 - w^2) sin(w t).
    length, depth: the tank's L along a_g and h (this case's by default)."""
    eta = np.zeros_like(t)
    for n in range(1, modes + 1, 2):
        k, w = n * math.pi / length, omega(n, length, depth)
        p = (w * w / G) * 4.0 * length / (n * n * math.pi ** 2) * a
        b, v = np.zeros_like(t), 0.0
        for i in range(len(t) - 1):
            h = t[i + 1] - t[i]
            slope = (p[i + 1] - p[i]) / h
            u0, v0 = b[i] - p[i] / w ** 2, v - slope / w ** 2  # minus the particular solution
            c, s = math.cos(w * h), math.sin(w * h)
            b[i + 1] = u0 * c + v0 / w * s + p[i + 1] / w ** 2
            v = -u0 * w * s + v0 * c + slope / w ** 2
        eta += b * math.cos(k * x)
    return eta


def elevations(run):
    """t and the elevations above the t = 0 level at the two gauges."""
    _, s = table(Path(run) / "probes_surface.csv")
    return s[:, 0], s[:, 1] - s[0, 1], s[:, 2] - s[0, 2]


def wave_heights(run):
    """[(x, SPH height, linear height, SPH crest time, linear crest time)] of a forced run."""
    _, gm = table(Path(run) / "ground_motion.csv")
    t, *etas = elevations(run)
    out = []
    for x, sph in zip(GAUGES, etas):
        lin = linear_elevation(x, gm[: len(t), 0], gm[: len(t), 1])
        window = t <= t[-1] - 0.2
        out.append((x, np.ptp(sph[window]), np.ptp(lin[window]), t[np.argmax(sph[window])],
                    t[np.argmax(lin[window])]))
    return out


def zero_crossing_period(t, y):
    """Mean period from the linearly interpolated upward zero crossings of y(t), or nan."""
    up = [t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
          for i in range(len(y) - 1) if y[i] < 0.0 <= y[i + 1]]
    return (up[-1] - up[0]) / (len(up) - 1) if len(up) >= 3 else math.nan


def free_frequency(run, after=2.5):
    """The angular frequency of the antisymmetric elevation after t = `after`."""
    t, left, right = elevations(run)
    y = 0.5 * (left - right)[t >= after]
    return 2 * math.pi / zero_crossing_period(t[t >= after], y - y.mean())


def spectrum_peak(t, y, a, f_lo=0.6, f_hi=1.1):
    """The angular frequency of the peak of |FFT(y)| / |FFT(a)| over [f_lo, f_hi] Hz (zero-padded
    8x)."""
    n = 8 * len(t)
    f = np.fft.rfftfreq(n, t[1] - t[0])
    ratio = np.abs(np.fft.rfft(y, n)) / np.maximum(np.abs(np.fft.rfft(a, n)), 1e-300)
    band = (f >= f_lo) & (f <= f_hi)
    return 2 * math.pi * f[band][np.argmax(ratio[band])]


def transfer_peak(run):
    """The peak of the transfer function of the antisymmetric elevation of a sweep run, and the
    same for linear theory under the same a_g(t) (how far the method itself is from w1)."""
    _, gm = table(Path(run) / "ground_motion.csv")
    t, left, right = elevations(run)
    a = gm[: len(t), 1]
    lin = 0.5 * (linear_elevation(GAUGES[0], t, a) - linear_elevation(GAUGES[1], t, a))
    return spectrum_peak(t, 0.5 * (left - right), a), spectrum_peak(t, lin, a)


def main():
    runs = dict(arg.split("=", 1) for arg in sys.argv[1:] if "=" in arg)
    plot = sys.argv[sys.argv.index("--plot") + 1] if "--plot" in sys.argv else None
    w1 = tabulated_omega(1)
    ok = abs(omega(1) / w1 - 1) < 1e-8
    print(f"w1 = {omega(1):.6f} rad/s (tabulated {w1:.6f})")
    if "forced" in runs:
        for x, h, hl, tc, tl in wave_heights(runs["forced"]):
            rel = h / hl - 1
            ok &= abs(rel) < 0.10
            print(f"forced: wave height at x = {x} m: {h:.4f} m, linear {hl:.4f} m "
                  f"({100 * rel:+.1f}%; 10%), highest crest at {tc:.2f} s (linear {tl:.2f} s)")
    if "free" in runs:
        w = free_frequency(runs["free"])
        ok &= abs(w / w1 - 1) < 0.02
        print(f"free: {w:.4f} rad/s vs w1 = {w1:.4f} rad/s ({100 * (w / w1 - 1):+.2f}%; 2%)")
    if "sweep" in runs:
        w, w_lin = transfer_peak(runs["sweep"])
        ok &= abs(w / w1 - 1) < 0.03
        print(f"sweep: transfer function peak {w:.4f} rad/s vs w1 = {w1:.4f} rad/s "
              f"({100 * (w / w1 - 1):+.2f}%; 3%); linear theory's own {w_lin:.4f} rad/s "
              f"({100 * (w_lin / w1 - 1):+.2f}%)")
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(len(runs), 1, figsize=(10, 3.2 * len(runs)), squeeze=False)
        for ax, (key, run) in zip(axes[:, 0], runs.items()):
            t, left, right = elevations(run)
            ax.plot(t, left, label="SPH, x = 0.05 m")
            _, gm = table(Path(run) / "ground_motion.csv")
            ax.plot(t, linear_elevation(0.05, gm[: len(t), 0], gm[: len(t), 1]), "--",
                    label="linear theory (inviscid)")
            ax.set_title(f"{key} ({Path(run).name})")
            ax.set_xlabel("t [s]")
            ax.set_ylabel("elevation [m]")
            ax.legend()
        fig.tight_layout()
        fig.savefig(plot, dpi=70)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
