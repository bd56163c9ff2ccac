#!/usr/bin/env python3
"""A clean end at any moment (issue "Know the cost before the run"):
- SIGTERM during a long set-up (the 3D dam break at dp = 5 mm: about 20 s of particle generation
  on 2 cores) stops the run within a second with exit 130, and run_info.json says where;
- memory exhausted (std::bad_alloc, injected by the test hook SEICHE_FAIL_IN_PHASE, see
  src/core/stop_signal.hpp) during the fluid's and the structure's set-up and during stepping ends with a clear error and exit 4,
  never a crash; the checkpoint written before the failure is intact (the run continues from it
  to the end).

    check_stop.py SEICHE SOURCE_DIR WORK_DIR
"""
import json
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

STOP_WITHIN = 1.0  # s from SIGTERM to exit (the bound)


def check(ok, message):
    if not ok:
        sys.exit("FAILED: " + message)


def status(out):
    return json.loads((out / "run_info.json").read_text())


def sigterm_during_setup(seiche, src, work):
    out = work / "setup_stop"
    p = subprocess.Popen([seiche, "run", str(src / "cases/dambreak_3d/case.toml"), "-o", str(out),
                          "--overwrite", "--set", "fluid.dp=0.005", "--set", "run.t_end=0.001"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not (out / "log.txt").exists() and p.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    time.sleep(1.0)  # well inside the particle generation
    if p.poll() is not None:
        check(False, f"the run ended before the signal: {p.stderr.read()[-1000:]}")
    sent = time.time()
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=120)
    latency = time.time() - sent
    print(f"SIGTERM during set-up: exit {p.returncode} after {latency:.2f} s")
    check(p.returncode == 130, f"exit {p.returncode}, not 130: {err[-1000:]}")
    check(latency < STOP_WITHIN, f"stopped {latency:.2f} s after SIGTERM (more than {STOP_WITHIN} s)")
    info = status(out)
    check(info["status"].startswith("interrupted during the fluid's set-up"),
          f"run_info.json status: {info['status']}")
    check(info["exit_code"] == 130, f"run_info.json exit_code {info['exit_code']}")


def failing_run(seiche, case, out, phase, *extra):
    env = {"SEICHE_FAIL_IN_PHASE": phase, "OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"}
    r = subprocess.run([seiche, "run", str(case), "-o", str(out), "--overwrite", *extra],
                       capture_output=True, text=True, timeout=600, env=env)
    check(r.returncode == 4, f"{phase}: exit {r.returncode}, not 4: {r.stderr[-1500:]}")
    check("out of memory during " + phase.split("@")[0] in r.stderr,
          f"{phase}: the error does not say where memory ran out: {r.stderr[-1500:]}")
    info = status(out)
    check(info["status"].startswith("failed: out of memory"), f"status {info['status']}")
    check(info["exit_code"] == 4, f"run_info.json exit_code {info['exit_code']}")
    return r


def out_of_memory(seiche, src, work):
    case = src / "cases/dambreak_2d/case.toml"
    short = ["--set", "run.t_end=0.05", "--set", "checkpoint.interval=0.02"]
    failing_run(seiche, case, work / "oom_setup", "the fluid's set-up (particles, walls, probes)",
                *short)
    failing_run(seiche, src / "cases/structure_plate_step/case.toml", work / "oom_structure",
                "the structure's set-up (mesh, numbering, assembly)")
    out = work / "oom_step"
    failing_run(seiche, case, out, "stepping@900", *short)
    saved = sorted((out / "checkpoints").glob("*.h5"))
    check(saved, "no checkpoint before the failure")
    rows = (out / "energies.csv").read_text().splitlines()
    check(len(rows) > 10 and all(r.count(",") == rows[0].count(",") for r in rows),
          "energies.csv damaged")
    r = subprocess.run([seiche, "run", str(case), "-o", str(out), "--restart", "latest", *short],
                       capture_output=True, text=True, timeout=600,
                       env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})
    check(r.returncode == 0, f"the restart from {saved[-1].name} failed: {r.stderr[-1500:]}")
    check(status(out)["status"] == "completed", "the restart did not complete")
    print(f"out of memory in the fluid's and the structure's set-up and at step 900: exit 4; restart from {saved[-1].name}: ok")


def main():
    seiche, src, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    sigterm_during_setup(seiche, src, work)
    out_of_memory(seiche, src, work)
    print("all stop checks passed")


if __name__ == "__main__":
    main()
