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

The automatic reduction of the coupling step (coupling.displacement_check = "reduce") on the
same run with a structure step ten times the case's (2 ms: the interface moves up to 0.39 dp in
one step, warned without the reduction): the steps that would move it more than dp/10 are taken
in sub-steps (dt/2, dt/4): no coupling step moves it more than dp/10, the structure's rows stay
at its whole steps of 2 ms, and the free end's dx follows the run at the case's 0.2 ms: its peak
within 2% (measured +0.05%), the largest difference at the common times within 2% of the peak
(measured 0.6%; the time of the peak is no measure: dx stays within 0.25% of its peak from 0.105
to 0.13 s).
A stop in the middle of a reduced step (the test hook SEICHE_STOP_AFTER_STEP: deterministic) and
a restart continue it bit for bit (one thread).
"""
import csv
import os
import subprocess
import sys

from cli_checks import SOURCE, WORK, check, finish, fresh, run, same_outputs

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


def columns(path):
    """The CSV file as {column name: [values]}."""
    rows = list(csv.DictReader(open(path)))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def free_end_dx(out):
    """The free end's horizontal displacement by time (rounded to 1 us)."""
    nodes = columns(out / "structure_nodes.csv")
    return {round(t, 6): x for t, x in zip(nodes["t [s]"], nodes["ux_1 [m]"])}


LONG_STEP = ["--set", "fluid.dp=0.004", "--set", "structure.analysis.dt=2.0e-3",
             "--set", "output.csv_interval=0.002"]
REDUCE = [*LONG_STEP, "--set", "coupling.displacement_check=\"reduce\""]
warned = fresh("gate_long_step_warned")
p = run("run", str(CASE / "case.toml"), "-o", str(warned), *LONG_STEP, "--set", "run.t_end=0.14")
check(p.returncode == 0 and "more than coupling.max_displacement * dp" in p.stderr,
      f"dt = 2 ms without the reduction: expected the dp/10 warning (exit {p.returncode})")
reduced = fresh("gate_long_step_reduced")
p = run("run", str(CASE / "case.toml"), "-o", str(reduced), *REDUCE, "--set", "run.t_end=0.14")
check(p.returncode == 0, f"reduce: exit {p.returncode}: {p.stderr[-800:]}")
check("warning" not in p.stderr, f"reduce: warnings in the run: {p.stderr[-800:]}")
check("taken in sub-steps" in p.stderr, "reduce: no step was taken in sub-steps")
history = columns(reduced / "coupling.csv")
print(f"reduce: largest interface displacement of a coupling step "
      f"{max(history['step_displacement/dp']):.3f} dp; up to "
      f"{max(history['coupling_steps']):.0f} coupling steps in a structure step")
check(max(history["step_displacement/dp"]) <= 0.1, "reduce: a coupling step moved more than dp/10")
check(max(history["coupling_steps"]) > 1, "reduce: coupling.csv shows no divided step")
t_rows = columns(reduced / "structure_nodes.csv")["t [s]"]
check(len(t_rows) == 71 and all(abs(t - 0.002 * k) < 1e-9 for k, t in enumerate(t_rows)),
      f"reduce: structure rows not at the whole steps of 2 ms: {t_rows[:4]} ... ({len(t_rows)})")
dx_short, dx_reduced = free_end_dx(out), free_end_dx(reduced)
peak_short, peak_reduced = max(dx_short.values()), max(dx_reduced.values())
apart = max(abs(x - dx_short[t]) for t, x in dx_reduced.items() if t in dx_short) / peak_short
print(f"peak dx: dt 0.2 ms {peak_short:.5f} m, dt 2 ms reduced {peak_reduced:.5f} m "
      f"({peak_reduced / peak_short - 1:+.2%}); largest difference {apart:.2%} of the peak")
check(abs(peak_reduced / peak_short - 1.0) < 0.02, "reduce: peak dx not within 2% of dt = 0.2 ms")
check(apart < 0.02, "reduce: dx history not within 2% of the peak of dt = 0.2 ms")

short = ["run", str(CASE / "case.toml"), *REDUCE, "--set", "run.t_end=0.08", "--threads", "1"]
whole = fresh("gate_reduced_whole")
p = run(*short, "-o", str(whole))
check(p.returncode == 0, f"reduce, restart reference: exit {p.returncode}: {p.stderr[-400:]}")
parts = fresh("gate_reduced_parts")
seiche = sys.argv[1]
p = subprocess.run([seiche, *short, "-o", str(parts)], capture_output=True, text=True,
                   timeout=600, env={**os.environ, "SEICHE_STOP_AFTER_STEP": "413"})
check(p.returncode == 130, f"reduce, stopped after step 413: exit {p.returncode}")
checkpoint = sorted((parts / "checkpoints").glob("*.h5"))[-1]
dump = subprocess.run(["h5dump", "-d", "/coupling/structure/substep", "-y", "-w0",
                       str(checkpoint)], capture_output=True, text=True).stdout
level, phase = (int(v) for v in dump.split("DATA {")[1].split("}")[0].split(","))
print(f"reduce: stopped at sub-step level {level}, {phase / 1024:.2f} of the structure's step")
check(phase != 0, "reduce: the stop fell on a whole structure step; choose another "
      "SEICHE_STOP_AFTER_STEP so that it tests the middle of a reduced one")
p = run(*short, "-o", str(parts), "--restart", "latest")
check(p.returncode == 0, f"reduce, restart: exit {p.returncode}: {p.stderr[-400:]}")
same_outputs(whole, parts, "restart in the middle of a reduced step")
finish()
