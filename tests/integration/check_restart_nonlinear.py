#!/usr/bin/env python3
"""Checkpoint and restart of nonlinear transient structure runs (issue 5, docs/conventions.md
"Checkpoint and restart"; the material history is part of the state).

Usage: check_restart_nonlinear.py SEICHE_EXECUTABLE SOURCE_DIR WORK_DIR

Case: nonlinear_restart/case.toml, a steel plate that yields under a sudden pressure (40 steps).
Reference: an uninterrupted run of the same case. At 1 thread a continued run must be bitwise
the same, so the check is exact equality of structure_energy.csv, structure_nodes.csv, the .pvd
and every frame file, the last one included (tolerance 0: any difference means state was lost -
the plastic strains, f_int of the HHT term, the energy sums - or the outputs were not resumed).
For average acceleration with consistent mass, and HHT alpha = -0.1 (where f_int of the last
step enters the residual) with lumped mass:
- run to N = 20 steps (checkpoint at the end), restart to 2N;
- run to 2N with a checkpoint every 5 ms, restart from the one at step 20 (the rows and frames
  after it are dropped and written again);
- a Newton failure (2 iterations allowed, no bisection) exits 3 with error_elements.vtu and a
  checkpoint of the last converged step that the error names; restarted with the case's own Newton settings it
  finishes as the uninterrupted run;
- SIGINT exits 130 with a checkpoint; the restart finishes.
Nonlinear static paths (cases/structure_plate_collapse: displacement control, 20 increments;
and the same plate under arc length): a checkpoint every 5 (arc: 2) increments, restart from
the one at increment 10 (arc: 4) of a finished run, bitwise the uninterrupted path (structure_load_displacement.csv,
structure_nodes.csv, frames); a Newton failure (2 iterations, no bisection) exits 3 with its
checkpoint and error_elements.vtu, and the restart with the case's own settings finishes as the
uninterrupted run.
Refused restarts (exit 2, one clear message): a checkpoint of another case (the case check), of
another mesh file under the same case file (the digest of the input files the checkpoint keeps), a
nonlinear static path with another end_time (its loads scale with t / end_time), a linear static
analysis (no checkpoints).
"""
import json
import subprocess
import sys

from cli_checks import SOURCE, WORK, check, finish, fresh, interrupt, run, same_outputs

CASE = str(SOURCE / "tests/integration/nonlinear_restart/case.toml")
ONE = ["--threads", "1"]


def must(r, what, code=0):
    check(r.returncode == code, f"{what}: exit {r.returncode}, expected {code}: {r.stderr[-1500:]}")
    return r


def plastic_strain(out):
    """Largest equivalent plastic strain in the last frame (None without VTK's python)."""
    try:
        from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    except ImportError:
        return None
    frames = sorted(out.glob("structure_*.vtu"))
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(frames[-1]))
    reader.Update()
    data = reader.GetOutput().GetCellData().GetArray("equivalent_plastic_strain")
    return max(data.GetValue(i) for i in range(data.GetNumberOfTuples()))


def check_continuations(name, opts):
    whole, split, mid, failed = (fresh(f"{name}_{k}") for k in ("whole", "split", "mid", "failed"))
    must(run("run", CASE, "-o", str(whole), *opts), f"{name} whole run")
    eps = plastic_strain(whole)
    check(eps is None or eps > 1e-4, f"{name}: the plate has not yielded (eps_p {eps})")

    half = ["--set", "run.t_end=0.01"]
    must(run("run", CASE, "-o", str(split), *opts, *half), f"{name} first half")
    r = must(run("run", CASE, "-o", str(split), *opts, "--restart", "latest"), f"{name} restart")
    check("restarting from" in r.stderr, f"{name}: restart not announced in the log")
    info = json.loads((split / "run_info.json").read_text())
    check(info["status"] == "completed" and info["steps"] == 20, f"{name} run_info: {info}")
    same_outputs(whole, split, f"{name} restart at N")

    every = ["--set", "checkpoint.interval=0.005", "--set", "checkpoint.keep=10"]
    must(run("run", CASE, "-o", str(mid), *opts, *every), f"{name} run with checkpoints")
    step20 = mid / "checkpoints/checkpoint_00000020.h5"
    if not step20.exists():
        step20 = sorted((mid / "checkpoints").glob("*20.h5"))[-1]
    must(run("run", CASE, "-o", str(mid), *opts, *every, "--restart", str(step20)),
         f"{name} restart from step 20 of a finished run")
    same_outputs(whole, mid, f"{name} restart from a mid-run checkpoint")

    weak = ["--set", "structure.nonlinear.max_iterations=2", "--set",
            "structure.nonlinear.max_cuts=0"]
    r = must(run("run", CASE, "-o", str(failed), *opts, *weak), f"{name} Newton failure", 3)
    check("Newton-Raphson failed" in r.stderr and "the last converged state" in r.stderr and
          "--restart latest" in r.stderr, f"{name}: the failure does not say where to go on: "
          f"{r.stderr[-800:]}")
    saved = sorted((failed / "checkpoints").glob("*.h5"))
    check(len(saved) == 1 and saved[0].name in r.stderr,
          f"{name}: the failure names no checkpoint of its own ({[p.name for p in saved]})")
    info = json.loads((failed / "run_info.json").read_text())
    check(info["exit_code"] == 3 and info["status"].startswith("failed"), f"{name}: {info}")
    # the elements around the worst DOF, a diagnostic beside the series (not compared below)
    error_vtu = failed / "error_elements.vtu"
    check(error_vtu.is_file() and "error_elements.vtu" in r.stderr,
          f"{name}: the failure wrote no error_elements.vtu: {r.stderr[-400:]}")
    error_vtu.unlink(missing_ok=True)
    must(run("run", CASE, "-o", str(failed), *opts, "--restart", "latest"),
         f"{name} restart after the failure")
    same_outputs(whole, failed, f"{name} restart after a Newton failure")


STATIC = str(SOURCE / "cases/structure_plate_collapse/case.toml")


def check_static_path(name, opts, every_n):
    """Restarts from the checkpoint at increment 2 every_n (checkpoints every every_n)."""
    whole, mid, failed = (fresh(f"static_{name}_{k}") for k in ("whole", "mid", "failed"))
    must(run("run", STATIC, "-o", str(whole), *opts), f"static {name}: whole path")
    every = ["--set", f"checkpoint.interval={every_n}", "--set", "checkpoint.keep=10"]
    must(run("run", STATIC, "-o", str(mid), *opts, *every), f"static {name}: with checkpoints")
    at = mid / f"checkpoints/checkpoint_{2 * every_n:010d}.h5"
    check(at.is_file(), f"static {name}: no checkpoint {at.name}: "
          f"{sorted(p.name for p in (mid / 'checkpoints').glob('*.h5'))}")
    r = must(run("run", STATIC, "-o", str(mid), *opts, *every, "--restart", str(at)),
             f"static {name}: restart from increment {2 * every_n}")
    check("restarting from" in r.stderr, f"static {name}: restart not announced in the log")
    same_outputs(whole, mid, f"static {name}: restart from increment {2 * every_n}")

    weak = ["--set", "structure.nonlinear.max_iterations=2", "--set",
            "structure.nonlinear.max_cuts=0"]
    r = must(run("run", STATIC, "-o", str(failed), *opts, *weak), f"static {name}: failure", 3)
    saved = sorted((failed / "checkpoints").glob("*.h5"))
    check("Newton-Raphson failed" in r.stderr and len(saved) == 1 and saved[0].name in r.stderr
          and "--restart latest" in r.stderr and (failed / "error_elements.vtu").is_file(),
          f"static {name}: the failure names no checkpoint or elements: {r.stderr[-800:]}")
    (failed / "error_elements.vtu").unlink(missing_ok=True)
    must(run("run", STATIC, "-o", str(failed), *opts, "--restart", "latest"),
         f"static {name}: restart after the failure")
    same_outputs(whole, failed, f"static {name}: restart after a Newton failure")
    r = run("run", STATIC, "-o", str(whole), *opts, "--set", "structure.analysis.end_time=2.0",
            "--restart", "latest")
    check(r.returncode == 2 and "was written for another case (structure.analysis.end_time"
          in r.stderr, f"static {name}: another end_time: exit {r.returncode}: {r.stderr}")


def check_sigint():
    cut = fresh("nonlinear_cut")
    longer = ["--set", "run.t_end=2.0"]
    code, err = interrupt([CASE, "-o", str(cut), *ONE, *longer], cut, "structure_000002.vtu")
    check(code == 130, f"nonlinear SIGINT: exit {code}, expected 130: {err[-1000:]}")
    check(len(list((cut / "checkpoints").glob("*.h5"))) == 1, "SIGINT wrote no checkpoint")
    info = json.loads((cut / "run_info.json").read_text())
    end = ["--set", f"run.t_end={info['simulated_time_s'] + 0.005}"]
    must(run("run", CASE, "-o", str(cut), *ONE, *end, "--restart", "latest"),
         "nonlinear restart after SIGINT")
    rows = (cut / "structure_energy.csv").read_text().splitlines()[1:]
    times = [float(l.split(",")[0]) for l in rows]
    check(all(b > a for a, b in zip(times, times[1:])) and len(times) == len(set(times)),
          "structure_energy.csv after SIGINT + restart: times not strictly increasing")


def check_refusals():
    done = WORK / "small_split"
    r = run("run", CASE, "-o", str(done), *ONE, "--set", "structure.mesh.nx=2", "--restart",
            "latest")
    check(r.returncode == 2 and "was written for another case" in r.stderr and
          "structure.mesh.nx: 4 -> 2" in r.stderr, f"another case: exit {r.returncode}: {r.stderr}")
    # The same case file with another mesh file: the case check passes, the input-file digest
    # does not.
    folder = fresh("mesh_case")
    folder.mkdir(parents=True)
    text = CASE_GMSH.replace("MESH", str(folder / "plate.msh"))
    (folder / "case.toml").write_text(text)
    make_mesh = SOURCE / "cases/structure_mcneice_slab/make_mesh.py"
    subprocess.run([sys.executable, str(make_mesh), "6", str(folder / "plate.msh")], check=True)
    out = folder / "run"
    must(run("run", str(folder / "case.toml"), "-o", str(out), *ONE), "gmsh plate run")
    subprocess.run([sys.executable, str(make_mesh), "12", str(folder / "plate.msh")], check=True)
    r = run("run", str(folder / "case.toml"), "-o", str(out), *ONE, "--restart", "latest")
    check(r.returncode == 2 and "was written with other input files" in r.stderr and
          "structure.mesh.file" in r.stderr, f"another mesh: exit {r.returncode}: {r.stderr}")
    linear = SOURCE / "cases/structure_scordelis_lo/case.toml"
    r = run("run", str(linear), "-o", str(done), "--restart", "latest")
    check(r.returncode == 2 and "writes no checkpoints" in r.stderr,
          f"restart of a linear static analysis: exit {r.returncode}: {r.stderr}")


CASE_GMSH = """
[run]
t_end = 1.5e-3

[structure.materials.steel]
type = "j2_plasticity"
E = 2.0e11
nu = 0.3
rho = 7850.0
fy = 2.5e8

[structure.mesh]
type = "gmsh"
file = "MESH"
thickness = 0.01
material = "steel"

[[structure.supports]]
set = "corner"
type = "dofs"
dofs = "uz"

[[structure.supports]]
set = "xmax"
type = "symmetry_x"

[[structure.supports]]
set = "ymax"
type = "symmetry_y"

[[structure.loads]]
type = "nodal_force"
set = "centre"
force = [0.0, 0.0, -1.0e3]

[structure.analysis]
type = "nonlinear_transient"
dt = 5.0e-4
"""

WORK.mkdir(parents=True, exist_ok=True)
check_continuations("small", ONE)
check_continuations("hht", ONE + ["--set", "structure.analysis.alpha=-0.1", "--set",
                                  "structure.analysis.lumped_mass=true"])
check_static_path("displacement", ONE, 5)
check_static_path("arc", ONE + ["--set", 'structure.nonlinear.control="arc_length"', "--set",
                                "structure.nonlinear.max_load_factor=1000.0", "--set",
                                "structure.nonlinear.max_steps=12", "--set",
                                "structure.nonlinear.desired_iterations=3"], 2)
check_sigint()
check_refusals()
finish()
