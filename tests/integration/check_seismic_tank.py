#!/usr/bin/env python3
"""The flexible steel tank under El Centro (cases/seismic_tank_2d), shortened for CI: a coarser
fluid (dp = 0.0625 m, H/dp = 24) and the record's first 3 s (its peak, 0.319 g, is at 2.04 s),
against the mechanical model of the same tank in cases/seismic_tank_2d/compare.py.

References and tolerances (README.md):
- the structure's hydrostatic start: the wall top's deflection under the still water against the
  cantilever in cylindrical bending under the triangular load rho g (H - z), w = q H^4 / (30 D)
  + q H^3 (H_w - H) / (24 D) (q = rho g H), within 2% (measured +0.0002%);
- the impulsive base shear (the run's total less the model's convective part) against the
  model's (the walls' wet modes by Rayleigh-Ritz, Veletsos) over the record's first strong
  pulses, t <= 2.7 s: correlation >= 0.95 (measured 0.975; 0.979 at the case's dp), the RMS of
  the difference <= 30% of the model's RMS (measured 23%; 22%), and the peak within 25%
  (measured -17%; -18%): the model's water is inviscid and its walls are damped by their own
  2% alone, while the SPH water (artificial viscosity alpha = 0.02) damps the wet mode further;
- the peak wave height 0.15 m from the left wall against linear sloshing theory (41 modes, 0.5%
  damping) within 20% (measured +10%): waves of 0.1 H at the wall are no longer small;
- the run: no particle lost, the interface within dp/10 per coupling step (no warning);
- westergaard.toml (the walls alone with Westergaard's added mass, 3 s): runs, and its added
  mass is 2 (7/12) rho H^2 b = 262.5 kg (the integral of the parabola over both walls), within
  1e-4.

    check_seismic_tank.py SEICHE SOURCE_DIR WORK_DIR
"""
import sys

from cli_checks import SOURCE, check, finish, fresh, run

CASE = SOURCE / "cases" / "seismic_tank_2d"
sys.path.insert(0, str(CASE))
import compare  # noqa: E402  (the mechanical model and the figures' definitions)

out = fresh("seismic_tank_short")
p = run("run", str(CASE / "case.toml"), "-o", str(out), "--threads", "1",
        "--set", "fluid.dp=0.0625", "--set", "run.t_end=3.0", "--set", "output.frame_interval=0.5")
check(p.returncode == 0, f"exit {p.returncode}: {p.stderr[-1500:]}")
if p.returncode != 0:
    finish()
check("warning" not in p.stderr, f"warnings in the run: {p.stderr[-800:]}")
en, energies = compare.table(out / "energies.csv")
check(energies[:, en.index("lost_particles [-]")].max() == 0, "no fluid particle lost")

names, nodes = compare.table(out / "structure_nodes.csv")
top = nodes[0, names.index([c for c in names if c.startswith("ux_")][3])]
q = compare.RHO * compare.G * compare.H
d = compare.E * compare.T ** 3 / (12.0 * (1.0 - compare.NU ** 2))
expected = (q * compare.H ** 4 / (30.0 * d)
            + q * compare.H ** 3 * (compare.WALL_H - compare.H) / (24.0 * d))
check(abs(-top / expected - 1.0) <= 0.02,
      f"hydrostatic start: wall top {-1000 * top:.2f} mm against {1000 * expected:.2f} mm (2%)")

walls, r, mo, rows = compare.figures(out)
figures = {name: (a, b) for name, a, b in rows}
corr, rms = compare.impulsive_agreement(r, mo)
check(corr >= 0.95 and rms <= 0.30,
      f"impulsive base shear over t <= {compare.STRONG} s: correlation {corr:.3f} (>= 0.95), "
      f"RMS difference {100 * rms:.1f}% (<= 30%)")
for name, tolerance in (("base shear, impulsive [N]", 0.25),
                        (f"wave height at x = {compare.GAUGE} m [m]", 0.20)):
    a, b = figures[name]
    check(abs(a / b - 1.0) <= tolerance,
          f"{name}: run {a:.4g} against the model's {b:.4g} ({100 * (a / b - 1):+.1f}%, "
          f"tolerance {100 * tolerance:.0f}%)")
wg = fresh("seismic_tank_westergaard")
p = run("run", str(CASE / "westergaard.toml"), "-o", str(wg), "--threads", "1",
        "--set", "run.t_end=3.0")
check(p.returncode == 0, f"westergaard.toml: exit {p.returncode}: {p.stderr[-800:]}")
added = 2.0 * 7.0 / 12.0 * compare.RHO * compare.H ** 2 * compare.B
line = [l for l in (wg / "log.txt").read_text().splitlines() if "Westergaard added mass" in l]
mass = float(line[0].split("Westergaard added mass on \"top\": ")[1].split(" kg")[0]) if line else 0
check(abs(mass / added - 1.0) <= 1e-4, f"Westergaard's added mass {mass} kg against {added:.4f} kg")
finish()
