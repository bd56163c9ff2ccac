#!/usr/bin/env python3
"""The coupled hydrostatic case in 3D (cases/coupled_hydrostatic_3d), shortened: a still water
column H = 0.1 m on a 0.2 m x 0.2 m aluminium plate (t = 2 mm, nu = 0.3) clamped on its four
edges, at the case's dp = 10 mm (H/dp = 10), 0.15 s.

Usage: check_coupling_3d.py SEICHE_EXECUTABLE SOURCE_DIR WORK_DIR

Reference: a clamped square plate under the uniform pressure q = rho g H = 981 Pa deflects at
its centre by w = 0.001265 q a^4 / D, D = E t^3 / (12 (1 - nu^2)) (Timoshenko & Woinowsky-Krieger,
Theory of plates and shells, 1959, table 35): 0.03873 mm.
- the structure alone (static) under the `hydrostatic` load of the same column: within 2% of
  the analytic value (measured +1.1%: a 4 x 4 nine-node mesh and the shear deformation of the
  shell);
- coupled (implicit, static start, particle forces): the mean centre deflection over
  t = 0.05-0.15 s within 3% of the structure alone (measured -0.3%) and its largest excursion
  within 10% of it; the total fluid force within 8% of the column's weight 39.24 N (measured
  -5%: the side walls' corner particles carry the rim, a strip of about dp/2 along the 0.8 m
  perimeter: 5% of the plate at dp = 10 mm).
"""
import csv

from cli_checks import SOURCE, WORK, check, finish, fresh, run

CASE = SOURCE / "cases" / "coupled_hydrostatic_3d" / "case.toml"
D = 7.0e10 * 0.002**3 / (12.0 * (1.0 - 0.3**2))
W = 0.001265 * 1000.0 * 9.81 * 0.1 * 0.2**4 / D
WEIGHT = 1000.0 * 9.81 * 0.2 * 0.2 * 0.1


def rows(path):
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(path))]


text = CASE.read_text()
structure = text[text.index("[structure.materials"):text.index("[coupling]")]
alone_case = WORK / "plate_alone.toml"
alone_case.parent.mkdir(parents=True, exist_ok=True)
alone_case.write_text("version = 1\n" + structure.replace('type = "transient"', 'type = "static"') +
                      '\n[[structure.loads]]\ntype = "hydrostatic"\nset = "top"\nlevel = 0.1\n')
alone = fresh("plate_alone")
p = run("run", str(alone_case), "-o", str(alone))
check(p.returncode == 0, f"structure alone: exit {p.returncode}: {p.stderr[-600:]}")
w_alone = -rows(alone / "structure_nodes.csv")[0]["uz_40 [m]"]
print(f"structure alone: {w_alone * 1e3:.5f} mm, analytic {W * 1e3:.5f} mm "
      f"({w_alone / W - 1:+.2%})")
check(abs(w_alone / W - 1) < 0.02, f"structure alone {w_alone} vs analytic {W}")

out = fresh("coupled_3d")
p = run("run", str(CASE), "-o", str(out), "--set", "fluid.dp=0.01", "--set", "run.t_end=0.15")
check(p.returncode == 0, f"coupled: exit {p.returncode}: {p.stderr[-800:]}")
w = [(r["t [s]"], -r["uz_40 [m]"]) for r in rows(out / "structure_nodes.csv")]
late = [d for t, d in w if t >= 0.05]
mean = sum(late) / len(late)
print(f"coupled: mean centre deflection {mean * 1e3:.5f} mm ({mean / w_alone - 1:+.2%} of the "
      f"structure alone), range {min(late) * 1e3:.5f}..{max(late) * 1e3:.5f} mm")
check(abs(mean / w_alone - 1) < 0.03, f"coupled mean {mean} vs structure alone {w_alone}")
check(max(abs(d / w_alone - 1) for d in late) < 0.10, "coupled deflection strays > 10%")
forces = [-r["Fz [N]"] for r in rows(out / "coupling.csv") if r["t [s]"] >= 0.05]
print(f"total fluid force {min(forces):.2f}..{max(forces):.2f} N, "
      f"the column's weight {WEIGHT:.2f} N")
check(all(abs(f / WEIGHT - 1) < 0.08 for f in forces), "total force off the column's weight > 8%")
finish()
