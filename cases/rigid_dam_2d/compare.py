#!/usr/bin/env python3
"""The hydrodynamic pressure on the rigid dam of cases/rigid_dam_2d against Westergaard (1933) and
Chopra (1967).

Usage: compare.py [harmonic=RUN] [elcentro=RUN] [scaled=RUN] [NAME=RUN ...] [--plot OUT.png]

- harmonic (case.toml): the amplitude of the hydrodynamic pressure at the forcing frequency on the
  dam face (a least-squares fit of a sin wt + b cos wt + c + d t over the whole periods after the
  ramp, README.md "Measures") against Chopra's compressible solution with the run's c0 (the
  primary reference), the incompressible one and Westergaard's parabola; the resultant (the
  midpoint sum of the 20 probes) likewise. 10% on the profile against Chopra for y/H <= 0.8 and
  against the finite tank's linear theory (surface waves included) for y/H <= 0.9, and on the
  resultant.
- scaled (elcentro_scaled.toml, the record compressed 4 times in time): the base shear (the
  resultant of p - p(t = 0) on the dam face) against the added-mass forces 0.5428 rho H^2 a_g(t)
  (exact, incompressible) and (7/12) rho H^2 a_g(t) (Westergaard) at the peak of |a_g|; 15%.
- elcentro (elcentro.toml, the record in real time) and any other elcentro*/scaled* runs: the
  same figures, reported only (in real time the reservoir's surface waves and sloshing carry much
  of the base shear: README.md).

Both runs are also set against the linear theory of the finite tank with its free surface
(tank_linear: incompressible, surface waves and sloshing included, for the run's own a_g(t)).
Prints each figure and exits 1 when one is outside its tolerance. The published series
tables are in data/ (README.md "Data provenance"); check_tables() reproduces
them. tests/integration/check_rigid_dam.py imports these functions for its shortened runs.
"""
import csv
import math
import sys
from pathlib import Path

import numpy as np

H, L, RHO, G = 0.5, 2.0, 1000.0, 9.81  # depth, reservoir length [m], rho0, |g| of the cases
DATA = Path(__file__).resolve().parent / "data"
SEGMENTS = 20  # the wall probes sit at the midpoints of 20 equal segments of the depth
HARMONIC = {"amplitude": 0.981, "frequency": 5.0, "ramp": 0.6}  # case.toml's ground motion
PROFILE_TOL, RESULTANT_TOL, PEAK_TOL = 0.10, 0.10, 0.15
PROFILE_TOP = 0.8  # the profile against Chopra for y/H <= this (README.md: the surface waves)
TANK_TOP = 0.9  # and against the finite tank's linear theory for y/H <= this


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def chopra(y, omega, c, depth=H, terms=4000, length=None):
    """Hydrodynamic pressure on a rigid vertical dam per rho a_g, at heights y above the base,
    for a harmonic a_g e^{i w t} (Chopra 1967, J. Eng. Mech. Div. ASCE 93(EM6):205-223; README.md
    "Theory" eq. 3): p(0, y) = sum_n (4 (-1)^(n-1) / ((2n-1) pi)) cos(lam_n y) / kappa_n,
    lam_n = (2n-1) pi / (2H), kappa_n = sqrt(lam_n^2 - w^2 / c^2) (c -> inf: incompressible);
    the resultant F = sum_n (4 / ((2n-1) pi)) / (lam_n kappa_n). length: a reservoir of that
    length with a rigid far wall moving with the ground (the factor tanh(kappa_n L / 2)).
    Complex above the first acoustic resonance (w > lam_1 c: radiation). Returns p, F."""
    n = np.arange(1, terms + 1)
    lam = (2 * n - 1) * math.pi / (2 * depth)
    kappa = np.sqrt((lam ** 2 - (omega / c) ** 2).astype(complex))
    coef = 4 * (-1.0) ** (n - 1) / ((2 * n - 1) * math.pi) / kappa
    if length is not None:
        coef = coef * np.tanh(kappa * length / 2)
    y = np.atleast_1d(np.asarray(y, dtype=float))
    p = np.cos(np.outer(y, lam)) @ coef
    force = np.sum(coef * (-1.0) ** (n - 1) / lam)
    if np.all(np.abs(p.imag) < 1e-12 * np.abs(p).max()) and abs(force.imag) < 1e-12:
        return p.real, force.real
    return p, force


def westergaard(y, depth=H):
    """Westergaard's (1933) parabola per rho a_g: p = (7/8) sqrt(H (H - y)); F = (7/12) H^2."""
    return 0.875 * np.sqrt(depth * (depth - np.asarray(y, dtype=float))), 7.0 / 12.0 * depth ** 2


def check_tables():
    """chopra() against the tables of data/ (4000-term series of Chopra 1967); returns
    the largest relative difference."""
    worst = 0.0
    head, prof = table(DATA / "rigid_dam_hydrodynamic_pressure_profiles_nondim.csv")
    y = prof[:, 0]
    for omega_ratio in (0.0, 0.5, 0.9, 1.5):
        tag = "Omega0" if omega_ratio == 0 else f"Omega{omega_ratio:g}"
        ref = prof[:, head.index(f"p_abs_over_rho_a_H_{tag}")]
        p, _ = chopra(y, omega_ratio * math.pi / 2, 1.0, depth=1.0)
        mask = ref > 1e-3
        worst = max(worst, np.max(np.abs(np.abs(p[mask]) / ref[mask] - 1)))
    west, _ = westergaard(y, 1.0)
    worst = max(worst, np.max(np.abs(west - prof[:, 2])))
    head, inst = table(DATA / "rigid_dam_dimensional_instances.csv")
    for row in inst:
        r = dict(zip(head, row))
        w = 2 * math.pi * r["f_exc_Hz"]
        p, force = chopra([0.0], w, r["C_m_s"], depth=r["H_m"])
        scale = RHO * r["ag_m_s2"]
        worst = max(worst, abs(scale * abs(p[0]) / r["p_base_chopra_compressible_Pa"] - 1),
                    abs(scale * abs(force) / r["F_chopra_compressible_N_per_m"] - 1))
    return worst


def tank_linear(t, a, ys, depth=H, length=L, modes=1601):
    """Linear potential theory of the finite tank with its free surface (incompressible; README.md
    "Theory" eq. 5): in the tank frame the odd sloshing modes cos(k_n x), k_n = n pi / L,
    w_n^2 = g k_n tanh(k_n H), with beta_n'' + w_n^2 beta_n = (w_n^2 / g) c_n a_g(t),
    c_n = 4 L / (n^2 pi^2) (Faltinsen & Timokha 2009 §5.4), solved exactly for a_g linear between
    the samples (Nigam & Jennings 1969); the hydrodynamic pressure at x = 0 per rho
        p(y) = sum_n c_n [a_g (1 - C_n(y)) + g beta_n C_n(y)],  C_n = cosh(k_n y) / cosh(k_n H),
    the first part impulsive (p = 0 on the surface: the finite-tank form of Chopra's c -> inf
    solution), the second the surface waves and sloshing. Returns (p_impulsive, p) per rho at
    the heights ys (rows: t) and (F_impulsive, F) per rho."""
    n = np.arange(1, modes + 1, 2)
    k = n * math.pi / length
    w = np.sqrt(G * k * np.tanh(k * depth))
    c = 4 * length / (n * n * math.pi ** 2)
    shape = np.exp(np.outer(np.asarray(ys) - depth, k)) * (1 + np.exp(-2 * np.outer(ys, k))) \
        / (1 + np.exp(-2 * k * depth))  # cosh(k y) / cosh(k H) without overflow
    lever = np.tanh(k * depth) / k  # the depth integral of C_n
    beta = np.zeros((len(t), len(n)))
    b, v = np.zeros(len(n)), np.zeros(len(n))
    for i in range(len(t) - 1):
        h = t[i + 1] - t[i]
        p0, p1 = c * w * w / G * a[i], c * w * w / G * a[i + 1]
        slope = (p1 - p0) / h
        u0, v0 = b - p0 / w ** 2, v - slope / w ** 2  # minus the particular solution
        cs, sn = np.cos(w * h), np.sin(w * h)
        b = u0 * cs + v0 / w * sn + p1 / w ** 2
        v = -u0 * w * sn + v0 * cs + slope / w ** 2
        beta[i + 1] = b
    p_imp = np.outer(a, (c * (1 - shape)).sum(axis=1))
    f_imp = a * np.sum(c * (depth - lever))
    return p_imp, p_imp + G * beta @ (c * shape).T, f_imp, f_imp + G * beta @ (c * lever)


def chopra_history(t, a, c, depth=H, pad=8):
    """Chopra's (1967) resultant for a ground acceleration history a(t) (uniform samples from
    rest), compressible water of sound speed c, infinite reservoir: each Fourier component
    A(w) e^{i w t} gives F(w) = chopra(w, c)'s resultant A(w) (above the first acoustic
    resonance w > pi c / (2H) complex: the radiation of outgoing waves). The record is padded
    with zeros to pad times its length against wrap-around. Returns F / rho at the samples."""
    n = pad * len(t)
    spectrum = np.fft.rfft(a, n)
    omega = 2 * math.pi * np.fft.rfftfreq(n, t[1] - t[0])
    transfer = np.array([complex(chopra([0.0], w, c, depth, terms=400)[1]) for w in omega])
    return np.fft.irfft(spectrum * transfer, n)[: len(t)]


def harmonic_fit(t, x, f, t0, t1):
    """Least squares x ~ a sin(w t) + b cos(w t) + c + d (t - t0) over t0 <= t <= t1 (whole
    periods): the constant takes the hydrostatic pressure, the trend the slow sloshing of mode 1.
    Returns (a, b): the components in phase with a_g = A sin(w t) and in quadrature."""
    m = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    w = 2 * math.pi * f
    basis = np.c_[np.sin(w * t[m]), np.cos(w * t[m]), np.ones(m.sum()), t[m] - t0]
    sol = np.linalg.lstsq(basis, x[m], rcond=None)[0]
    return sol[0], sol[1]


def probe_heights():
    return (np.arange(SEGMENTS) + 0.5) * H / SEGMENTS


def wall_probes(run):
    """t and the dam-face probes (columns 1..20 of probes_wall.csv)."""
    _, w = table(Path(run) / "probes_wall.csv")
    return w[:, 0], w[:, 1:1 + SEGMENTS]


def run_c0(run):
    """c0 of the run, from its resolved case."""
    for line in (Path(run) / "resolved.toml").read_text().splitlines():
        key, _, value = line.partition("=")
        if key.strip() == "c0":
            return float(value.split("#")[0])
    raise KeyError("c0")


def harmonic_window(t_end, motion=HARMONIC):
    """The whole periods after the ramp up to t_end."""
    period = 1.0 / motion["frequency"]
    t0 = motion["ramp"]
    return t0, t0 + math.floor((t_end - t0) / period + 1e-6) * period


def harmonic_profile(run, motion=HARMONIC):
    """In-phase and quadrature amplitudes of the hydrodynamic pressure per rho A H at the probe
    heights, the resultant per rho A H^2 (midpoint sum), and the tank theory's same figures for
    the run's own a_g(t)."""
    t, p = wall_probes(run)
    t0, t1 = harmonic_window(t[-1], motion)
    f, scale = motion["frequency"], RHO * motion["amplitude"] * H
    comps = np.array([harmonic_fit(t, p[:, j], f, t0, t1) for j in range(SEGMENTS)]) / scale
    force = p.sum(axis=1) * H / SEGMENTS
    resultant = np.array(harmonic_fit(t, force, f, t0, t1)) / (scale * H)
    _, gm = table(Path(run) / "ground_motion.csv")
    _, p_tank, _, f_tank = tank_linear(gm[:, 0], gm[:, 1], probe_heights())
    tank = np.array([harmonic_fit(gm[:, 0], p_tank[:, j] * RHO, f, t0, t1)[0]
                     for j in range(SEGMENTS)]) / scale
    tank_f = harmonic_fit(gm[:, 0], f_tank * RHO, f, t0, t1)[0] / (scale * H)
    return comps, resultant, tank, tank_f, (t0, t1)


def harmonic_report(run, motion=HARMONIC, top=PROFILE_TOP):
    """Prints the profile and the resultant against the references; returns the failures."""
    comps, resultant, tank, tank_f, (t0, t1) = harmonic_profile(run, motion)
    c0 = run_c0(run)
    w = 2 * math.pi * motion["frequency"]
    y = probe_heights()
    exact, f_exact = chopra(y, w, c0)
    incomp, f_incomp = chopra(y, 0.0, math.inf)
    west, f_west = westergaard(y)
    exact, incomp, west = exact / H, incomp / H, west / H
    f_exact, f_incomp, f_west = f_exact / H ** 2, f_incomp / H ** 2, f_west / H ** 2
    omega_ratio = 4 * H * motion["frequency"] / c0
    print(f"harmonic {motion['frequency']} Hz, A = {motion['amplitude']} m/s^2, c0 = {c0} m/s "
          f"(Omega = 4Hf/c0 = {omega_ratio:.3f}); fit over {t0:.2f}-{t1:.2f} s")
    print("  y/H    SPH p/(rho A H) (quad.)  Chopra c0  incompr.  Westergaard  tank theory  "
          "SPH/Chopra-1  SPH/Westergaard-1")
    failures = []
    for j in range(SEGMENTS):
        rel, rel_w = comps[j, 0] / exact[j] - 1, comps[j, 0] / west[j] - 1
        print(f"  {y[j] / H:.3f}  {comps[j, 0]:8.4f} ({comps[j, 1]:+.4f})     {exact[j]:.4f}    "
              f"{incomp[j]:.4f}    {west[j]:.4f}       {tank[j]:.4f}       {100 * rel:+6.1f}%"
              f"        {100 * rel_w:+6.1f}%")
        if y[j] / H <= top + 1e-9 and abs(rel) > PROFILE_TOL:
            failures.append(f"profile at y/H = {y[j] / H:.3f}: {100 * rel:+.1f}% of Chopra")
        rel_t = comps[j, 0] / tank[j] - 1
        if y[j] / H <= TANK_TOP + 1e-9 and abs(rel_t) > PROFILE_TOL:
            failures.append(f"profile at y/H = {y[j] / H:.3f}: {100 * rel_t:+.1f}% of the tank")
    rel, rel_w = resultant[0] / f_exact - 1, resultant[0] / f_west - 1
    print(f"  resultant F/(rho A H^2): SPH {resultant[0]:.4f} (quadrature {resultant[1]:+.4f}); "
          f"Chopra c0 {f_exact:.4f} ({100 * rel:+.1f}%), incompressible {f_incomp:.4f}, "
          f"Westergaard {f_west:.4f} ({100 * rel_w:+.1f}%), tank theory {tank_f:.4f}")
    base = 1.5 * comps[0, 0] - 0.5 * comps[1, 0]  # linear extrapolation to y = 0
    print(f"  base (extrapolated) p/(rho A H): SPH {base:.4f}; Chopra c0 "
          f"{chopra([0.0], w, c0)[0][0] / H:.4f}; Westergaard 0.8750")
    for name, r in (("Chopra", rel), ("Westergaard", rel_w)):
        if abs(r) > RESULTANT_TOL:
            failures.append(f"resultant {100 * r:+.1f}% of {name}")
    return failures


def base_shear(run, start=0.0):
    """t, the base shear from the dam face's hydrodynamic pressure (p - p at t = start, the
    midpoint sum) [N/m], and a_g(t) at the probes' rows."""
    t, p = wall_probes(run)
    i0 = int(np.argmin(np.abs(t - start)))
    force = (p - p[i0]).sum(axis=1) * H / SEGMENTS
    _, gm = table(Path(run) / "ground_motion.csv")
    return t, force, np.interp(t, gm[:, 0], gm[:, 1]), gm


def elcentro_report(run, window=None, start=0.0):
    """The base shear at the peak of |a_g| (within window) against the added-mass forces, and
    against Chopra's compressible resultant with the run's c0 and the linear tank theory for the
    run's a_g(t) (both beside them). Returns the failures (the added-mass forces, 15%)."""
    t, force, a, gm = base_shear(run, start)
    m = np.ones_like(t, dtype=bool) if window is None else (t >= window[0]) & (t <= window[1])
    i = np.flatnonzero(m)[np.argmax(np.abs(a[m]))]
    refs = elcentro_references(run, t, a, gm)
    exact, west = refs["exact"][i], refs["westergaard"][i]
    rel, rel_w = force[i] / exact - 1, force[i] / west - 1
    print(f"El Centro ({Path(run).name}), c0 = {run_c0(run)} m/s: peak |a_g| = "
          f"{abs(a[i]):.3f} m/s^2 at t = {t[i]:.4f} s")
    print(f"  base shear there: SPH {force[i]:.1f} N/m; exact incompressible 0.5428 rho H^2 a_g "
          f"= {exact:.1f} N/m ({100 * rel:+.1f}%); Westergaard (7/12) rho H^2 a_g = {west:.1f} "
          f"N/m ({100 * rel_w:+.1f}%)")
    print(f"  beside them: Chopra compressible (c = c0) {refs['chopra'][i]:.1f} N/m "
          f"({100 * (force[i] / refs['chopra'][i] - 1):+.1f}%); finite tank with its surface "
          f"waves (incompressible) {refs['tank'][i]:.1f} N/m "
          f"({100 * (force[i] / refs['tank'][i] - 1):+.1f}%)")
    j = np.flatnonzero(m)[np.argmax(np.abs(force[m]))]
    k = np.flatnonzero(m)[np.argmax(np.abs(refs["tank"][m]))]
    print(f"  largest |base shear| in the window: SPH {force[j]:.1f} N/m at t = {t[j]:.4f} s; "
          f"tank theory {refs['tank'][k]:.1f} N/m at {t[k]:.4f} s; added mass "
          f"{exact:.1f} N/m at {t[i]:.4f} s")
    return [f"El Centro peak {100 * r:+.1f}% of {name}" for name, r in
            (("the exact added mass", rel), ("Westergaard", rel_w)) if abs(r) > PEAK_TOL]


def elcentro_references(run, t, a, gm):
    """The base shear references at the probes' rows t [N/m]."""
    _, _, _, f_tank = tank_linear(gm[:, 0], gm[:, 1], probe_heights())
    f_chopra = chopra_history(gm[:, 0], gm[:, 1], run_c0(run))
    return {"exact": chopra([0.0], 0.0, math.inf)[1] * RHO * a,
            "westergaard": westergaard([0.0])[1] * RHO * a,
            "chopra": RHO * np.interp(t, gm[:, 0], f_chopra),
            "tank": RHO * np.interp(t, gm[:, 0], f_tank)}


def history_panel(ax, run, title, tank=True, span=None):
    t, force, a, gm = base_shear(run)
    refs = elcentro_references(run, t, a, gm)
    m = np.ones_like(t, dtype=bool) if span is None else (t >= span[0]) & (t <= span[1])
    ax.plot(t[m], force[m] / 1e3, "r-", lw=0.9, label="SPH, dam face")
    ax.plot(t[m], refs["exact"][m] / 1e3, "b-", lw=0.8,
            label="added mass 0.543 rho H^2 a_g (exact)")
    ax.plot(t[m], refs["westergaard"][m] / 1e3, "k:", lw=0.8, label="Westergaard 7/12 rho H^2 a_g")
    if tank:
        ax.plot(t[m], refs["tank"][m] / 1e3, "g--", lw=0.8, label="finite tank with surface waves")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("hydrodynamic base shear [kN/m]")
    ax.set_title(f"{title}, c0 = {run_c0(run):g} m/s", fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def profile_panel(ax, run):
    comps, _, tank, _, _ = harmonic_profile(run)
    c0 = run_c0(run)
    yy = np.linspace(0, H, 101)
    w = 2 * math.pi * HARMONIC["frequency"]
    ax.plot(westergaard(yy)[0] / H, yy / H, "k:", label="Westergaard (1933)")
    ax.plot(chopra(yy, 0.0, math.inf)[0] / H, yy / H, "b--", label="exact, incompressible")
    ax.plot(chopra(yy, w, c0)[0] / H, yy / H, "b-", label=f"Chopra (1967), c = c0 = {c0:g} m/s")
    ax.plot(tank, probe_heights() / H, "g^", ms=4, label="finite tank with surface waves")
    ax.plot(comps[:, 0], probe_heights() / H, "ro", ms=4, label="SPH (in phase with a_g)")
    ax.set_xlabel("p / (rho a_g H)")
    ax.set_ylabel("y / H")
    ax.set_title(f"harmonic {HARMONIC['frequency']:g} Hz, 0.1 g: dam-face pressure amplitude",
                 fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def plot(out, runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [k for k in ("harmonic", "elcentro", "scaled") if k in runs]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4.5), squeeze=False)
    for ax, key in zip(axes[0], panels):
        if key == "harmonic":
            profile_panel(ax, runs[key])
        elif key == "elcentro":
            history_panel(ax, runs[key], "El Centro N-S, real time", span=(1.0, 3.5))
        else:
            history_panel(ax, runs[key], "El Centro N-S, time / 4 (Froude)", span=(0.25, 0.875))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


def main(argv):
    """harmonic=RUN (checked), elcentro*=RUN (reported: the surface waves dominate, README.md),
    scaled*=RUN (the time-compressed record; the one named scaled is checked)."""
    runs = dict(a.split("=", 1) for a in argv if "=" in a and not a.startswith("--"))
    worst = check_tables()
    print(f"chopra() reproduces data/'s tables within {worst:.1e}")
    failures = [] if worst < 1e-6 else [f"tables: {worst:.2g}"]
    for key, run in runs.items():
        if key == "harmonic":
            failures += harmonic_report(run)
        elif key == "scaled":
            failures += elcentro_report(run)
        elif key.startswith(("elcentro", "scaled")):
            elcentro_report(run)
    if "--plot" in argv:
        plot(argv[argv.index("--plot") + 1], runs)
    for f in failures:
        print("OUTSIDE TOLERANCE:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
