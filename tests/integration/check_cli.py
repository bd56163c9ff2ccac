#!/usr/bin/env python3
"""End-to-end checks of the `seiche` executable.

Usage: check_cli.py SEICHE_EXECUTABLE SOURCE_DIR WORK_DIR

- every broken case in tests/integration/bad_cases/ makes `seiche check` exit 2 with the message
  its first line expects, and nothing else on stderr but that one error line;
- every example in cases/*/case.toml runs (fluid cases in a shortened form, --set run.t_end=...),
  exits 0, and writes what docs/conventions.md lists (structure cases: structure.pvd with .vtu frames
  that VTK reads, with a displacement field); fluid cases (case.toml, resolved.toml, run_info.json, log.txt, fluid.pvd,
  boundary.pvd, energies.csv), and its ParaView frames open in VTK's own reader with the expected
  arrays, counts and times; every benchmark case in bench/*/*.toml passes `seiche check`;
- the built-in default case runs (`seiche run` without CASE);
- a second run into the same folder is refused (exit 2) unless --overwrite;
- a run that blows up exits 3 with error_particles.vtp and its earlier frames intact;
- `seiche doc` matches docs/case-file.md (the reference is kept generated from the schema);
- the pair loops with SEICHE_SIMD=baseline give the same output files, byte for byte, as the
  default (AVX2 where the processor has it); a bad SEICHE_SIMD exits 2 before any output.
"""
import csv
import json
import os
import subprocess
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy

from cli_checks import SEICHE, SOURCE, WORK, check, finish, fresh, run, same_outputs



def check_bad_cases():
    cases = sorted((SOURCE / "tests/integration/bad_cases").glob("*.toml"))
    check(len(cases) >= 10, f"only {len(cases)} broken cases")
    for case in cases:
        expected = case.read_text().splitlines()[0].removeprefix("# expect: ")
        r = run("check", str(case))
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        check(r.returncode == 2, f"{case.name}: exit {r.returncode}, expected 2")
        check(len(lines) == 1 and expected in lines[0],
              f"{case.name}: expected one line with '{expected}', got {lines}")


def read_pvd(path):
    root = ET.parse(path).getroot()
    return [(float(d.get("timestep")), path.parent / d.get("file"))
            for d in root.iter("DataSet")]


def check_frames(out, stream, kind):
    frames = read_pvd(out / f"{stream}.pvd")
    check(len(frames) >= 2, f"{out.name}/{stream}.pvd: {len(frames)} frames")
    times = [t for t, _ in frames]
    check(times[0] == 0.0 and times == sorted(times), f"{stream}.pvd times {times}")
    counts = set()
    for t, file in frames:
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(str(file))
        reader.Update()
        data = reader.GetOutput()
        n = data.GetNumberOfPoints()
        counts.add(n)
        pd = data.GetPointData()
        for name, comps in [("velocity", 3), ("pressure", 1), ("density", 1), ("id", 1),
                            ("type", 1)]:
            a = pd.GetArray(name)
            check(a is not None and a.GetNumberOfComponents() == comps
                  and a.GetNumberOfTuples() == n, f"{file.name}: array {name}")
        types = vtk_to_numpy(pd.GetArray("type"))
        check((types == kind).all(), f"{file.name}: type should be {kind}")
        tv = data.GetFieldData().GetArray("TimeValue")
        check(tv is not None and abs(tv.GetValue(0) - t) < 1e-9, f"{file.name}: TimeValue")
        rho = vtk_to_numpy(pd.GetArray("density"))
        check(n > 0 and (rho > 900).all() and (rho < 1100).all(), f"{file.name}: density range")
    return counts


def check_run_folder(out, case_name):
    for name in ["case.toml", "resolved.toml", "run_info.json", "log.txt", "fluid.pvd",
                 "boundary.pvd", "energies.csv"]:
        check((out / name).is_file(), f"{case_name}: {name} missing")
    info = json.loads((out / "run_info.json").read_text())
    check(info["status"] == "completed" and info["exit_code"] == 0, f"{case_name}: run_info {info}")
    with open(out / "energies.csv") as f:
        rows = list(csv.reader(f))
    check(rows[0][0] == "t [s]" and all("[" in c for c in rows[0]), f"energies header {rows[0]}")
    check(float(rows[1][0]) == 0.0, "energies.csv has no t = 0 row")
    masses = {row[4] for row in rows[1:]}
    check(len(masses) == 1, f"{case_name}: fluid mass changed: {masses}")
    counts = check_frames(out, "fluid", 0)
    check(len(counts) == 1, f"{case_name}: fluid particle count changed between frames {counts}")
    check_frames(out, "boundary", 1)
    check("t_end" in (out / "resolved.toml").read_text(), "resolved.toml lacks defaults")


def check_structure_folder(out, case_name):
    for name in ["case.toml", "resolved.toml", "run_info.json", "log.txt", "structure.pvd"]:
        check((out / name).is_file(), f"{case_name}: {name} missing")
    frames = read_pvd(out / "structure.pvd")
    check(len(frames) >= 1, f"{case_name}: no structure frames")
    for t, file in frames[:3]:
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(str(file))
        reader.Update()
        grid = reader.GetOutput()
        check(grid.GetNumberOfCells() > 0, f"{file.name}: no cells")
        d = grid.GetPointData().GetArray("displacement")
        check(d is not None and d.GetNumberOfComponents() == 3
              and d.GetNumberOfTuples() == grid.GetNumberOfPoints(), f"{file.name}: displacement")


def check_cantilever_elcentro(out):
    """The example's peak tip deflection against the first-mode response-spectrum estimate
    Gamma_1 phi_1(tip) D(T1, 2%) = 1.566 x 13.45 mm = 21.06 mm (1.566 at the tip of a uniform
    Euler-Bernoulli cantilever, from its exact first mode shape; D from the exact SDOF response
    to El Centro, which tests/seismic checks against Chopra's spectrum). Tolerance 1%: the plate strip is not quite a beam (nu) and the
    higher modes add about 0.3%."""
    nodes = out / "structure_nodes.csv"
    if not nodes.is_file():
        return check(False, f"{nodes} missing")
    with open(nodes) as f:
        rows = list(csv.reader(f))
    cols = [i for i, name in enumerate(rows[0]) if name.startswith("uz")]
    peak = max(abs(float(row[i])) for row in rows[1:] for i in cols)
    check(abs(peak / 0.02106 - 1) < 0.01, f"cantilever under El Centro: peak tip {peak} m")


# Examples run shortened in CI: fluid cases to 0.01 s, these structure cases as given.
FLUID_SHORT = ["--set", "run.t_end=0.01", "--set", "output.frame_interval=0.004"]
STRUCTURE_SHORT = {"structure_cantilever_elcentro": ["--set", "run.t_end=6"]}
# A case whose ground motion ramps up over 3 s (0.6 s) cannot stop at 0.01 s (a ramp longer than
# the run is refused): to the end of its ramp, coarse (h/dp = 10, about 2 s), frames at the start
# and the end only
# (a .pvd timestep has 9 significant digits: above 1 s it differs from the frame's TimeValue by
# more than the 1e-9 s check_frames allows, unless it is a round number).
FLUID_SHORT_FOR = {"sloshing_2d": ["--set", "run.t_end=3.0", "--set", "fluid.dp=0.05",
                                   "--set", "output.frame_interval=5.0"],
                   "rigid_dam_2d": ["--set", "run.t_end=0.6", "--set", "fluid.dp=0.05",
                                    "--set", "output.frame_interval=5.0"],
                   # 3D: h/dp = 5, 250 fluid particles, about 5 s
                   "sloshing_3d": ["--set", "run.t_end=3.0", "--set", "fluid.dp=0.1",
                                   "--set", "output.frame_interval=5.0"]}


def check_examples():
    for case in sorted((SOURCE / "cases").glob("*/case.toml")):
        out = WORK / case.parent.name
        fluid = "[fluid" in case.read_text()
        short = (FLUID_SHORT_FOR.get(case.parent.name, FLUID_SHORT) if fluid
                 else STRUCTURE_SHORT.get(case.parent.name, []))
        r = run("run", str(case), "-o", str(out), "--overwrite", "--threads", "1", *short)
        check(r.returncode == 0, f"{case}: exit {r.returncode}: {r.stderr[-2000:]}")
        if r.returncode == 0:
            (check_run_folder if fluid else check_structure_folder)(out, case.parent.name)
    check_cantilever_elcentro(WORK / "structure_cantilever_elcentro")
    variants = [c for c in (SOURCE / "cases").glob("*/*.toml") if c.name != "case.toml"]
    for case in sorted(variants) + sorted((SOURCE / "bench").glob("*/*.toml")):  # stay valid
        r = run("check", str(case))
        check(r.returncode == 0, f"{case}: seiche check exit {r.returncode}: {r.stderr[-2000:]}")


def check_default_and_refusal():
    out = WORK / "default"
    r = run("run", "-o", str(out), "--overwrite", "--set", "run.t_end=0.002", "--threads", "1")
    check(r.returncode == 0, f"default case: exit {r.returncode}: {r.stderr[-2000:]}")
    check("built-in default case" in r.stderr, "default case not announced in the log")
    r = run("run", "-o", str(out), "--set", "run.t_end=0.002")
    check(r.returncode == 2 and "--overwrite" in r.stderr, f"re-run not refused: {r.stderr}")


def check_blow_up():
    """A run that blows up (absurd gravity) exits 3, names the particle and step, writes the
    offending particles to error_particles.vtp, keeps the frames written so far and records the
    failure in run_info.json."""
    out = WORK / "blow_up"
    case = SOURCE / "cases/dambreak_2d/case.toml"
    r = run("run", str(case), "-o", str(out), "--overwrite", "--threads", "1",
            "--set", "fluid.gravity=[0.0, 0.0, -1e200]")
    check(r.returncode == 3, f"blow-up: exit {r.returncode}, expected 3")
    check("non-finite" in r.stderr and "particle id" in r.stderr and "at step" in r.stderr,
          f"blow-up message: {r.stderr[-500:]}")
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(out / "error_particles.vtp"))
    reader.Update()
    check(reader.GetOutput().GetNumberOfPoints() > 0, "error_particles.vtp empty or unreadable")
    check(len(read_pvd(out / "fluid.pvd")) >= 1, "the frames written before the failure are gone")
    info = json.loads((out / "run_info.json").read_text())
    check(info["exit_code"] == 3 and info["status"].startswith("failed"), f"run_info {info}")


def check_doc():
    r = run("doc")
    check(r.returncode == 0, "seiche doc failed")
    check(r.stdout == (SOURCE / "docs/case-file.md").read_text(),
          "docs/case-file.md is stale: regenerate it with `seiche doc > docs/case-file.md`")
    check(run("version").returncode == 0, "seiche version failed")
    check(run("frobnicate").returncode == 1, "an unknown subcommand should exit 1")


def run_with_simd(simd, *args):
    env = dict(os.environ, SEICHE_SIMD=simd)
    return subprocess.run([SEICHE, *args], capture_output=True, text=True, timeout=600, env=env)


def check_simd_override():
    case = str(SOURCE / "cases/dambreak_2d/case.toml")
    short = ("--threads", "1", "--set", "run.t_end=0.1")
    default, baseline = fresh("simd_default"), fresh("simd_baseline")
    r = run("run", case, "-o", str(default), *short)
    check(r.returncode == 0, f"2D dam break: exit {r.returncode}: {r.stderr[-2000:]}")
    r = run_with_simd("baseline", "run", case, "-o", str(baseline), *short)
    check(r.returncode == 0 and "pair loops baseline" in r.stderr,
          f"SEICHE_SIMD=baseline: exit {r.returncode}: {r.stderr[-2000:]}")
    same_outputs(default, baseline, "SEICHE_SIMD=baseline against the default pair loops")
    bad = fresh("simd_bad")
    r = run_with_simd("sse9", "run", case, "-o", str(bad), *short)
    check(r.returncode == 2 and "SEICHE_SIMD=sse9" in r.stderr and not bad.exists(),
          f"bad SEICHE_SIMD: exit {r.returncode}, folder {bad.exists()}: {r.stderr[-500:]}")


WORK.mkdir(parents=True, exist_ok=True)
check_bad_cases()
check_examples()
check_default_and_refusal()
check_blow_up()
check_simd_override()
check_doc()
finish()
