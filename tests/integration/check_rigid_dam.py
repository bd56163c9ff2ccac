#!/usr/bin/env python3
"""The rigid dam of cases/rigid_dam_2d, shortened (H/dp = 25 as the case files; README.md):

1. Theory: compare.chopra reproduces the project's tables of Chopra's series (data/: 4000 terms,
   the incompressible base 0.7425 and resultant 0.5428, the dimensional instances, e.g. H = 0.5 m,
   c = 22.15 m/s, 2 Hz, a = 0.981 m/s^2: p_base 370.7 Pa, F 135.2 N/m).
2. Harmonic (case.toml to 1.4 s: the 0.6 s ramp and 4 periods at 5 Hz): the hydrodynamic pressure
   on the dam face at the forcing frequency within 10% of Chopra's compressible solution with the
   code's c0 for y/H <= 0.8, and above, up to y/H = 0.9, of the linear theory of the finite tank
   with its surface waves; the resultant within 10% of Chopra's and of Westergaard's
   (7/12) rho a H^2.
   Westergaard's parabola itself cannot be met pointwise: it is an approximation, 18% above the
   exact solution at the base (0.875 against 0.7425 rho a H) and 0 -> 0.36 against 0.079 at the
   top probe; the base is checked to read the exact value, not the parabola's.
3. El Centro 1940 N-S compressed 4 times in time (elcentro_scaled.toml, Froude similitude: in
   real time the surface waves and sloshing of a 0.5 m reservoir carry much of the base shear,
   README.md), the record's 1.5-2.5 s started by a 0.05 s ramp: the base shear from the
   hydrodynamic pressure at the peak of |a_g| (2.04 s of the record) within 15% of the
   added-mass force 0.5428 rho H^2 a_g (exact, incompressible) and of Westergaard's
   (7/12) rho H^2 a_g.

    check_rigid_dam.py SEICHE SOURCE_DIR WORK_DIR
"""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np


def check(ok, message):
    if not ok:
        sys.exit("FAILED: " + message)
    print("ok:", message)


def run(seiche, case, out, *extra):
    r = subprocess.run([seiche, "run", str(case), "-o", str(out), "--overwrite", "--threads",
                        "1", "--quiet", *extra], capture_output=True, text=True, timeout=600)
    check(r.returncode == 0, f"{case.name} {' '.join(extra)} exits 0 "
          f"(got {r.returncode}: {r.stderr[-800:]})")


def theory():
    worst = compare.check_tables()
    # Reference: the 4000-term series tables of data/ (README.md "Data provenance"); the same
    # series summed here, so only rounding separates them.
    check(worst < 1e-6, f"Chopra's series reproduces data/'s tables (largest difference "
          f"{worst:.1e})")
    p, force = compare.chopra([0.0], 0.0, math.inf, depth=1.0)
    check(abs(p[0] - 0.7424537) < 1e-6 and abs(force - 0.5427545) < 1e-6,
          f"incompressible base {p[0]:.4f}, resultant {force:.4f} (8G/pi^2, 14 zeta(3)/pi^3)")
    p, force = compare.chopra([0.0], 2 * math.pi * 2.0, 22.15, depth=0.5)
    check(abs(1000 * 0.981 * p[0] - 370.7476) < 1e-3 and abs(1000 * 0.981 * force - 135.2354)
          < 1e-3, f"H = 0.5 m, c = 22.15 m/s, 2 Hz, 0.1 g: p_base {981 * p[0]:.1f} Pa, "
          f"F {981 * force:.1f} N/m")


def harmonic(seiche, source, work):
    out = work / "harmonic"
    run(seiche, source / "cases/rigid_dam_2d/case.toml", out, "--set", "run.t_end=1.4")
    comps, resultant, tank, tank_f, _ = compare.harmonic_profile(out)
    c0 = compare.run_c0(out)
    y = compare.probe_heights()
    w = 2 * math.pi * compare.HARMONIC["frequency"]
    exact, f_exact = compare.chopra(y, w, c0)
    exact, f_exact = exact / compare.H, f_exact / compare.H ** 2
    # Reference: Chopra (1967) for a rigid dam and compressible water with c = the code's c0
    # (README.md "Theory" eq. 2; Omega = 4 H f / c0 = 0.125 here, +0.8% over the incompressible
    # solution). Tolerance 10% (the issue's, there set on Westergaard) for y/H <= 0.8: the finite
    # tank's surface waves and sloshing lower the pressure by 2% at the base to 4% at y/H = 0.725
    # (linear tank theory, compare.tank_linear), H/dp = 25 adds its own; measured -1.2 ... -5.9%
    # (README.md). Above, the waves lower it by 5-14% (y/H = 0.825-0.925): there the reference is
    # the linear theory of the tank simulated, eq. 5, with its surface waves (incompressible:
    # 0.8% below Chopra's c0 here), 10% up to y/H = 0.9 (measured -5.1%, -1.9%). The top probe
    # (0.6 dp below the surface, a few tens of Pa) is not compared.
    for j in range(len(y)):
        rel, rel_t = comps[j, 0] / exact[j] - 1, comps[j, 0] / tank[j] - 1
        if y[j] / compare.H <= compare.PROFILE_TOP + 1e-9:
            check(abs(rel) < compare.PROFILE_TOL, f"y/H = {y[j] / compare.H:.3f}: p = "
                  f"{comps[j, 0]:.4f} rho A H vs Chopra {exact[j]:.4f} ({100 * rel:+.1f}%), "
                  f"within 10%")
        elif y[j] / compare.H <= compare.TANK_TOP + 1e-9:
            check(abs(rel_t) < compare.PROFILE_TOL, f"y/H = {y[j] / compare.H:.3f}: p = "
                  f"{comps[j, 0]:.4f} rho A H vs the tank's linear theory {tank[j]:.4f} "
                  f"({100 * rel_t:+.1f}%; Chopra {exact[j]:.4f}), within 10%")
    # The quadrature component: below the first acoustic resonance the pressure is in phase with
    # a_g (Chopra's solution is real for Omega < 1); 2% of the base value is far above the fit's
    # noise (measured 0.2%) and far below a phase error of a tenth of a period (59%).
    check(np.abs(comps[:16, 1]).max() < 0.02 * exact[0],
          f"in phase with a_g (largest quadrature {np.abs(comps[:16, 1]).max():.4f} rho A H)")
    _, f_west = compare.westergaard([0.0])
    f_west /= compare.H ** 2
    for name, ref in (("Chopra (c = c0)", f_exact), ("Westergaard's 7/12", f_west)):
        # Reference: the resultant of Chopra's solution (0.5469 rho A H^2 at Omega = 0.125) and
        # Westergaard's (7/12 = 0.5833, 7% above the exact 0.5428). Tolerance 10% (the issue's);
        # measured -2.7% / -8.8% at 1.8 s (README.md).
        rel = resultant[0] / ref - 1
        check(abs(rel) < compare.RESULTANT_TOL, f"resultant {resultant[0]:.4f} rho A H^2 vs "
              f"{name} {ref:.4f} ({100 * rel:+.1f}%), within 10%")
    base = 1.5 * comps[0, 0] - 0.5 * comps[1, 0]
    # The "within 10% of Westergaard" cannot hold at the base if the SPH is right:
    # Westergaard's parabola is 18% above the exact solution there. The base (extrapolated from
    # the two lowest probes) must read the exact value (10%) and so be more than 5% below the
    # parabola's 0.875.
    check(abs(base / exact[0] - 1) < 0.10 and base < 0.95 * 0.875,
          f"base {base:.4f} rho A H: the exact {exact[0]:.4f}, not Westergaard's 0.875")


def elcentro(seiche, source, work):
    folder = work / "elcentro"
    folder.mkdir(parents=True, exist_ok=True)
    case_dir = source / "cases/rigid_dam_2d"
    record = np.genfromtxt(case_dir.parent / "structure_cantilever_elcentro/elcentro1940_ns.csv",
                           delimiter=",", skip_header=1)
    start, end = 1.5, 2.5  # of the record; 0.375-0.625 s compressed 4 times
    keep = (record[:, 0] >= start - 1e-9) & (record[:, 0] <= end + 1e-9)
    with open(folder / "window.csv", "w") as f:
        f.write("t_s,ag_g,ag_m_s2\n")
        for t, ag, ms2 in record[keep]:
            f.write(f"{t - start:.2f},{ag},{ms2}\n")
    text = (case_dir / "elcentro_scaled.toml").read_text()
    text = text.replace('file = "../structure_cantilever_elcentro/elcentro1940_ns.csv"',
                        'file = "window.csv"\nramp = 0.05')
    (folder / "case.toml").write_text(text)
    out = folder / "out"
    run(seiche, folder / "case.toml", out, "--set", f"run.t_end={(end - start) / 4}")
    # Reference: a rigid dam on incompressible water feels the added-mass force
    # 0.5428 rho H^2 a_g(t) at every instant (Chopra 1967, the c -> inf limit; README.md "Theory"
    # eq. 4), and Westergaard's (7/12) rho H^2 a_g(t). Tolerance 15% (the issue's): c0 = 320 m/s
    # puts the acoustic resonance at 160 Hz, 4 times the compressed record's content; the finite
    # tank's surface waves (+5% at the peak by the linear tank theory over the whole record) and
    # the SPH's acoustic noise remain; measured in the README.
    failures = compare.elcentro_report(out, window=(0.1, (end - start) / 4))
    check(not failures, "El Centro (time / 4) peak base shear within 15% of the added-mass "
          f"forces {failures}")


def main():
    seiche, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    sys.path.insert(0, str(source / "cases/rigid_dam_2d"))
    global compare
    import compare  # the case's theory and figures
    work.mkdir(parents=True, exist_ok=True)
    theory()
    harmonic(seiche, source, work)
    elcentro(seiche, source, work)


main()
