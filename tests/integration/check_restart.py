#!/usr/bin/env python3
"""Checkpoint, restart and signals of `seiche run` (issue 5, docs/conventions.md "Checkpoint and restart").

Usage: check_restart.py SEICHE_EXECUTABLE SOURCE_DIR WORK_DIR

Reference: an uninterrupted run of the same case. At a fixed thread count a continued run must
be bitwise the same, so the check is exact equality of the CSV histories, the .pvd and every
frame file (tolerance 0: any difference means state was lost or the outputs were not resumed).
- Verlet (whose previous-step history is part of the state): restart from a checkpoint in the
  middle of a run; a run to T (which lands on T) continued to 2T equals the whole run before T;
- symplectic with Lo & Shao viscosity and SPS turbulence (whose stress is part of the state):
  SIGINT during the run exits 130 with a checkpoint, `--restart latest` finishes it;
- a structure-only transient (Newmark state u, v, a and the HHT load): run to T, restart to 2T,
  and SIGINT + restart;
- a structure under a recorded ground motion: run to T, restart to 2T (bitwise), and a restart
  after the record file was edited is refused;
- checkpoint.interval and keep: the newest `keep` checkpoints are kept;
- bad restarts each exit 2 (1 for a usage error) with one clear message, leaving the run's
  files as they were.
Nonlinear transients (with the material history): check_restart_nonlinear.py.
"""
import json
import re
import shutil
import xml.etree.ElementTree as ET

from cli_checks import SOURCE, WORK, check, finish, fresh, interrupt, run, same_outputs

CASE = str(SOURCE / "cases/dambreak_2d/case.toml")
COARSE = ["--threads", "1", "--set", "fluid.dp=0.0028575", "--set", "output.frame_interval=0.005"]


def frames_after(folder, t):
    """The frame files of `folder` listed in its .pvd files at times after t."""
    files = []
    for pvd in folder.glob("*.pvd"):
        for d in ET.parse(pvd).getroot().iter("DataSet"):
            if float(d.get("timestep")) > t:
                files.append(folder / d.get("file"))
    return files


def check_verlet_split():
    """Verlet (its previous-step history is state): restart from a checkpoint in the middle of
    a run = the uninterrupted run, bitwise (the frames after the checkpoint deleted first, so
    the restart must write them again); and a run to T (its last step lands on T, the Verlet
    history restarts) continued to 2T: the same as the whole run until T, landing on 2T."""
    opts = COARSE + ["--set", "fluid.time.integrator=verlet", "--set", "run.t_end=0.04",
                     "--set", "checkpoint.interval=0.02", "--set", "checkpoint.keep=5"]
    whole, split = fresh("verlet_whole"), fresh("verlet_split")
    r = run("run", CASE, "-o", str(whole), *opts)
    check(r.returncode == 0, f"verlet whole run: exit {r.returncode}: {r.stderr[-1000:]}")
    r = run("run", CASE, "-o", str(split), *opts)
    check(r.returncode == 0, f"verlet second run: exit {r.returncode}: {r.stderr[-1000:]}")
    middle = re.search(r"checkpoint at t = ([0-9.e+-]+) s \(step (\d+)\): (\S+)", r.stderr)
    check(middle is not None and float(middle[1]) < 0.04, "no checkpoint in the middle of the run")
    if middle is None:
        return
    for frame in frames_after(split, float(middle[1])):
        frame.unlink()
    r = run("run", CASE, "-o", str(split), *opts, "--restart", middle[3])
    check(r.returncode == 0, f"verlet restart: exit {r.returncode}: {r.stderr[-1000:]}")
    check("restarting from" in r.stderr, "restart not announced in the log")
    info = json.loads((split / "run_info.json").read_text())
    check(info["restarted_from"].endswith(".h5") and info["status"] == "completed",
          f"run_info after restart: {info}")
    same_outputs(whole, split, "verlet restart")
    landed = fresh("verlet_landed")
    r = run("run", CASE, "-o", str(landed), *opts, "--set", "run.t_end=0.02")
    check(r.returncode == 0, f"verlet to 0.02: exit {r.returncode}: {r.stderr[-1000:]}")
    r = run("run", CASE, "-o", str(landed), *opts, "--restart", "latest")
    check(r.returncode == 0, f"verlet restart at 0.02: exit {r.returncode}: {r.stderr[-1000:]}")
    a = (whole / "energies.csv").read_text().splitlines()
    b = (landed / "energies.csv").read_text().splitlines()
    before = [row for row in a if row[0] != "t" and float(row.split(",")[0]) < 0.02]
    check(b[: len(before) + 1] == a[: len(before) + 1], "verlet landed on 0.02: rows before differ")
    check(b[len(before) + 1].startswith("0.02,") and b[-1].startswith("0.04,"),
          f"verlet landed on 0.02: rows {b[len(before) + 1][:20]} ... {b[-1][:20]}")
    check(all(row.split(",")[1] != "nan" for row in b[1:]), "verlet after landing: nan")


def check_sigint():
    opts = COARSE + ["--set", "fluid.time.integrator=symplectic", "--set",
                     "fluid.viscosity.model=lo_shao", "--set", "fluid.viscosity.turbulence=sps",
                     "--set", "run.t_end=0.2"]
    whole, cut = fresh("sigint_whole"), fresh("sigint_cut")
    r = run("run", CASE, "-o", str(whole), *opts)
    check(r.returncode == 0, f"symplectic whole run: exit {r.returncode}: {r.stderr[-1000:]}")
    code, err = interrupt([CASE, "-o", str(cut), *opts], cut, "fluid/fluid_000004.vtp")
    check(code == 130, f"SIGINT: exit {code}, expected 130: {err[-1000:]}")
    info = json.loads((cut / "run_info.json").read_text())
    check(info["status"] == "interrupted" and info["simulated_time_s"] < 0.2,
          f"run_info after SIGINT: {info}")
    check("--restart latest" in err, "the interrupted run does not say how to continue")
    check(len(list((cut / "checkpoints").glob("checkpoint_*.h5"))) == 1,
          "SIGINT wrote no checkpoint")
    r = run("run", CASE, "-o", str(cut), *opts, "--restart", "latest")
    check(r.returncode == 0, f"restart after SIGINT: exit {r.returncode}: {r.stderr[-1000:]}")
    same_outputs(whole, cut, "restart after SIGINT")


def check_structure():
    case = str(SOURCE / "cases/structure_plate_step/case.toml")
    whole, split, cut = fresh("plate_whole"), fresh("plate_split"), fresh("plate_cut")
    end = ["--set", "run.t_end=0.03"]
    r = run("run", case, "-o", str(whole), *end)
    check(r.returncode == 0, f"plate whole run: exit {r.returncode}: {r.stderr[-1000:]}")
    r = run("run", case, "-o", str(split), "--set", "run.t_end=0.0151")
    check(r.returncode == 0, f"plate first half: exit {r.returncode}: {r.stderr[-1000:]}")
    r = run("run", case, "-o", str(split), *end, "--restart", "latest")
    check(r.returncode == 0, f"plate restart: exit {r.returncode}: {r.stderr[-1000:]}")
    same_outputs(whole, split, "structure restart")
    long_run = ["--set", "run.t_end=30"]
    code, err = interrupt([case, "-o", str(cut), *long_run], cut, "structure_000004.vtu")
    check(code == 130, f"structure SIGINT: exit {code}, expected 130: {err[-1000:]}")
    r = run("run", case, "-o", str(cut), *end, "--restart", "latest")
    check(r.returncode == 0, f"structure restart after SIGINT: {r.stderr[-1000:]}")
    energy = (cut / "structure_energy.csv").read_text().splitlines()[1:]
    times = [float(l.split(",")[0]) for l in energy]
    check(all(b > a for a, b in zip(times, times[1:])),
          "structure_energy.csv after SIGINT + restart: times not strictly increasing")
    static = SOURCE / "cases/structure_scordelis_lo/case.toml"
    r = run("run", str(static), "-o", str(cut), "--restart", "latest")
    check(r.returncode == 2 and "writes no checkpoints" in r.stderr,
          f"restart of a static analysis: exit {r.returncode}: {r.stderr}")
    fluid_checkpoint = sorted((WORK / "verlet_split/checkpoints").glob("*.h5"))[-1]
    r = run("run", case, "-o", str(cut), "--restart", str(fluid_checkpoint))
    check(r.returncode == 2 and "holds no structure state" in r.stderr,
          f"structure restart from a fluid checkpoint: exit {r.returncode}: {r.stderr}")


def check_ground_motion():
    folder = fresh("gm_case")
    shutil.copytree(SOURCE / "cases/structure_cantilever_elcentro", folder)
    case = str(folder / "case.toml")
    whole, split = fresh("gm_whole"), fresh("gm_split")
    r = run("run", case, "-o", str(whole), "--set", "run.t_end=1.0")
    check(r.returncode == 0, f"ground motion whole run: exit {r.returncode}: {r.stderr[-1000:]}")
    r = run("run", case, "-o", str(split), "--set", "run.t_end=0.5")
    check(r.returncode == 0, f"ground motion first half: exit {r.returncode}: {r.stderr[-1000:]}")
    r = run("run", case, "-o", str(split), "--set", "run.t_end=1.0", "--restart",
            "latest")
    check(r.returncode == 0, f"ground motion restart: exit {r.returncode}: {r.stderr[-1000:]}")
    same_outputs(whole, split, "ground motion restart")
    record = folder / "elcentro1940_ns.csv"
    record.write_text(record.read_text().replace("0.02,0.0063,", "0.02,0.0064,", 1))
    r = run("run", case, "-o", str(split), "--set", "run.t_end=1.5", "--restart",
            "latest")
    check(r.returncode == 2 and "was written with other input files" in r.stderr
          and "structure.ground_motion[0].file = elcentro1940_ns.csv" in r.stderr,
          f"restart after the record changed: exit {r.returncode}: {r.stderr[-1000:]}")


def check_rotation():
    out = fresh("rotation")
    r = run("run", CASE, "-o", str(out), *COARSE, "--set", "run.t_end=0.03", "--set",
            "checkpoint.interval=0.005", "--set", "checkpoint.keep=2")
    check(r.returncode == 0, f"rotation run: exit {r.returncode}: {r.stderr[-1000:]}")
    kept = sorted((out / "checkpoints").glob("*"))
    check(len(kept) == 2 and all(p.name.startswith("checkpoint_") for p in kept),
          f"keep = 2 kept {[p.name for p in kept]}")
    check(r.stderr.count("checkpoint at t =") >= 6, "fewer checkpoints than interval 0.005 asks")
    return out


def check_bad_restarts(done):
    def refused(args, expected, code=2, what=""):
        before = {p: p.stat().st_mtime_ns for p in done.rglob("*") if p.is_file()}
        r = run("run", CASE, *args)
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        check(r.returncode == code, f"{what}: exit {r.returncode}, expected {code}: {r.stderr}")
        check(any(expected in l for l in lines), f"{what}: no '{expected}' in {lines}")
        after = {p: p.stat().st_mtime_ns for p in done.rglob("*") if p.is_file()}
        check(before == after, f"{what}: the run's files changed")

    refused(["-o", str(WORK / "never_ran"), "--restart", "latest"], "does not exist",
            what="restart without a run")
    empty = fresh("empty_run")
    empty.mkdir(parents=True)
    (empty / "note.txt").write_text("not a run\n")
    refused(["-o", str(empty), "--restart", "latest"], "no checkpoint in",
            what="restart without checkpoints")
    refused(["-o", str(done), *COARSE, "--set", "fluid.dp=0.002", "--restart", "latest"],
            "fluid.dp: 0.0028575 -> 0.002", what="restart with another spacing")
    garbage = WORK / "garbage.h5"
    garbage.write_bytes(b"not an HDF5 file\n" * 100)
    refused(["-o", str(done), *COARSE, "--restart", str(garbage)], "not a readable HDF5 file",
            what="restart from a damaged file")
    latest = sorted((done / "checkpoints").glob("*.h5"))[-1]
    truncated = WORK / "truncated.h5"
    truncated.write_bytes(latest.read_bytes()[: latest.stat().st_size // 2])
    refused(["-o", str(done), *COARSE, "--restart", str(truncated)], "checkpoint",
            what="restart from a truncated file")
    refused(["-o", str(done), *COARSE, "--restart", "latest", "--overwrite"], "excludes",
            code=1, what="--restart with --overwrite")
    r = run("run", CASE, "-o", str(done), *COARSE, "--set", "run.t_end=0.035", "--set",
            "fluid.time.cfl=0.1", "--restart", "latest")
    check(r.returncode == 0, f"a restart with a longer t_end and a lower CFL: {r.stderr[-800:]}")


WORK.mkdir(parents=True, exist_ok=True)
check_verlet_split()
check_sigint()
check_structure()
check_ground_motion()
check_bad_restarts(check_rotation())
finish()
