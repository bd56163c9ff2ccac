#!/usr/bin/env python3
"""The elastic gate of Antoci et al. (2007) end to end (cases/elastic_gate_2d), shortened: a
coarse fluid (dp = 4 mm, H/dp = 35) and t = 0.14 s, just past the free end's first peak.

Usage: check_elastic_gate.py SEICHE_EXECUTABLE SOURCE_DIR WORK_DIR

References and tolerances (cases/elastic_gate_2d/compare.py --check, README.md): the peak
horizontal displacement of the free end within 15% of the experiment's 0.0464 m (measured
-9.5% here, -12.8% at the case's dp = 2 mm), its time within 15% of the mean peak time of three
published SPH-FEM / ISPH / SPH-VCPM models, 0.117 s (measured -2.6%; the experiment's 0.16 s is
met by none of them), the peak vertical displacement within 15% of their mean 0.0139 m
(measured +3.2%). The run itself: large rotations (corotational shells, HHT), implicit
coupling, no Newton failure (no bisection in the log) and the interface within dp/10 per
coupling step (no warning).
"""
import subprocess
import sys

from cli_checks import SOURCE, WORK, check, finish, fresh, run

CASE = SOURCE / "cases" / "elastic_gate_2d"
out = fresh("elastic_gate_short")
p = run("run", str(CASE / "case.toml"), "-o", str(out), "--set", "fluid.dp=0.004",
        "--set", "run.t_end=0.14")
check(p.returncode == 0, f"exit {p.returncode}: {p.stderr[-800:]}")
check("bisecting" not in p.stderr, "the structure's Newton iterations failed and bisected a step")
check("warning" not in p.stderr, f"warnings in the run: {p.stderr[-800:]}")
cmp = subprocess.run([sys.executable, str(CASE / "compare.py"), f"dp4={out}", "--check"],
                     capture_output=True, text=True)
print(cmp.stdout)
check(cmp.returncode == 0, f"compare.py --check: {cmp.stdout[-600:]} {cmp.stderr[-400:]}")
finish()
