#!/usr/bin/env python3
"""Figures of a Lobovsky et al. (2014) H = 300 mm run against the experiment.

Usage: compare.py LABEL=RUN.csv [LABEL=RUN.csv ...] [--plot OUT.png]

RUN.csv is what tests/sph/lobovsky_2d.cpp (validate_lobovsky_2d) writes: t_s, T = t sqrt(g/H),
then p/(rho g H) at sensors 1-4 read as probe_k (fluid probe 1.5 dp in front of the wall) and
wall_k (wall pressure at the sensor). For each run and reading it prints, for sensor 2 (z = 15 mm):
the first-impact peak (T in [2.3, 3.3]) raw and averaged over 1 ms, the impulse (integral of
p/(rho g H) dT over T = 2.3-3.3), the second-impact peak time (T in [5, 7]), the fraction of
T = 2.3-7 inside the experiments' 2.5-97.5 % band; for sensor 1 (z = 3 mm) the impact time (first
T with p > 0.5 rho g H) and peak. References (reference/README.md): the sensor-2 median peak 1.87
at T = 2.60 (band 1.76-1.97 there; peak of the band limits 1.77-2.03), median impulse 1.00,
second peak of the median at T = 6.03; event 5: sensor 1 impact T = 2.445, peak 3.04.
"""
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REF = HERE / "reference"
MS_IN_T = 1.0e-3 / 0.17488  # 1 ms in units of sqrt(H/g), H = 0.3 m


def load(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data


def window(t, lo, hi):
    return (t >= lo) & (t <= hi)


def moving_average(t, p, width):
    """Mean over [t - width/2, t + width/2] of the piecewise-linear signal (irregular samples)."""
    out = np.full_like(p, np.nan)
    fine = np.arange(t[0], t[-1], width / 20.0)
    pf = np.interp(fine, t, np.nan_to_num(p))
    c = np.concatenate([[0.0], np.cumsum(pf) * (width / 20.0)])
    for i, ti in enumerate(t):
        a = np.searchsorted(fine, ti - width / 2)
        b = np.searchsorted(fine, ti + width / 2)
        if b > a:
            out[i] = (c[b] - c[a]) / ((b - a) * width / 20.0)
    return out


def figures(d, reading, band):
    t = d["T"]
    p2 = d[f"{reading}2"]
    w = window(t, 2.3, 3.3)
    k = np.nanargmax(np.where(w, p2, -np.inf))
    avg = moving_average(t, p2, MS_IN_T)
    ka = np.nanargmax(np.where(w, avg, -np.inf))
    impulse = np.trapz(np.nan_to_num(p2[w]), t[w])
    w2 = window(t, 5.0, 7.0)
    k2 = np.nanargmax(np.where(w2, p2, -np.inf)) if w2.any() else None
    p1 = d[f"{reading}1"]
    hit = np.nonzero((t > 2.0) & (np.nan_to_num(p1) > 0.5))[0]
    w7 = window(t, 2.3, 7.0)
    inside = None
    if w7.sum() > 1:
        lo = np.interp(t, band[:, 0], band[:, 1])
        hi = np.interp(t, band[:, 0], band[:, 3])
        ok = (p2 >= lo) & (p2 <= hi)
        dt = np.gradient(t)
        inside = float((dt * ok)[w7].sum() / dt[w7].sum())
    return {
        "peak2": (p2[k], t[k]),
        "peak2_1ms": (avg[ka], t[ka]),
        "impulse2": impulse,
        "second2": (p2[k2], t[k2]) if k2 is not None else (np.nan, np.nan),
        "impact1": t[hit[0]] if len(hit) else np.nan,
        "peak1": np.nanmax(np.where(window(t, 2.3, 3.3), p1, -np.inf)),
        "band": inside,
        "nan2": float(np.isnan(p2[w]).mean()),
    }


def main(argv):
    plot = None
    runs = []
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "--plot":
            plot = args.pop(0)
        else:
            label, path = a.split("=", 1)
            runs.append((label, load(path)))
    band = np.loadtxt(REF / "lobovsky2014_H300_sensor2_percentile_band.csv", delimiter=",",
                      skiprows=1)
    print("reference: sensor 2 median peak 1.87 at T 2.60, impulse 1.00, second peak T 6.03; "
          "sensor 1 (event 5) impact T 2.445, peak 3.04")
    print(f"{'run':18s} {'reading':7s} {'peak2':>6s} {'@T':>5s} {'1ms':>6s} {'impulse2':>8s} "
          f"{'2nd@T':>6s} {'impact1':>7s} {'peak1':>6s} {'in band':>7s} {'NaN2':>5s}")
    for label, d in runs:
        for reading in ("probe", "wall"):
            f = figures(d, reading, band)
            band_txt = "-" if f["band"] is None else f"{100 * f['band']:.0f}%"
            print(f"{label:18s} {reading:7s} {f['peak2'][0]:6.2f} {f['peak2'][1]:5.2f} "
                  f"{f['peak2_1ms'][0]:6.2f} {f['impulse2']:8.3f} {f['second2'][1]:6.2f} "
                  f"{f['impact1']:7.3f} {f['peak1']:6.2f} {band_txt:>7s} "
                  f"{100 * f['nan2']:4.0f}%")
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax, zoom) = plt.subplots(2, 1, figsize=(9, 8))
        for a in (ax, zoom):
            a.fill_between(band[:, 0], band[:, 1], band[:, 3], color="0.85",
                           label="experiments 2.5-97.5 %")
            a.plot(band[:, 0], band[:, 2], "k", lw=1, label="experiments, median")
            a.set_xlabel("T = t sqrt(g/H)")
            a.set_ylabel("p / (rho g H), sensor 2 (z = 15 mm)")
        for label, d in runs:
            for reading, style in (("probe", ":"), ("wall", "-")):
                ax.plot(d["T"], d[f"{reading}2"], style, lw=0.8, label=f"{label}, {reading}")
                zoom.plot(d["T"], moving_average(d["T"], d[f"{reading}2"], MS_IN_T), style,
                          lw=1.0, label=f"{label}, {reading}, 1 ms mean")
        ax.set_xlim(2.0, 7.0)
        ax.set_ylim(-0.2, 5.0)
        zoom.set_xlim(2.3, 3.3)
        zoom.set_ylim(-0.5, 8.0)
        ax.legend(fontsize=7)
        zoom.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(plot, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1:])
