#!/usr/bin/env python3
"""Runs the example cases (shortened where long) and the integration cases with two seiche
binaries and compares every output file byte for byte: the check that a refactoring changed no
result. Checkpoints (HDF5) are compared dataset by dataset (h5dump, Debian's hdf5-tools), with
the datasets that moved between checkpoint layouts matched by name (see MOVED).

    scripts/compare_runs.py --old OLD_BIN --new NEW_BIN [--work DIR] [--threads 1,2]
                            [--cases NAME,...] [--reuse-old]

Not compared: log.txt and run_info.json (timestamps, wall times), the checkpoint envelope (root
attributes); resolved.toml may gain lines (new keys with their defaults), never lose or change
one. A fluid run's last step now lands on t_end (it used to pass it), so for fluid cases
the last frame, the last CSV row, the last .pvd entry and the last checkpoint are left out and
everything before them must be identical. Exit 0 when everything compared is identical.
"""
import argparse
import filecmp
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

SHORT_3D = ["--set", "run.t_end=0.05", "--set", "output.frame_interval=0.01",
            "--set", "checkpoint.interval=0.02"]
# name: (case file, extra arguments, is a fluid case)
CASES = {
    "dambreak_2d": ("cases/dambreak_2d/case.toml", ["--set", "run.t_end=0.1",
                                                   "--set", "checkpoint.interval=0.05"], True),
    "dambreak_3d": ("cases/dambreak_3d/case.toml", [*SHORT_3D], True),
    "dambreak_3d_verlet": ("cases/dambreak_3d/case.toml",
                           [*SHORT_3D, "--set", "fluid.time.integrator=verlet"], True),
    "dambreak_3d_pc": ("cases/dambreak_3d/case.toml",
                       [*SHORT_3D, "--set", "fluid.time.integrator=predictor_corrector"], True),
    "cantilever_elcentro": ("cases/structure_cantilever_elcentro/case.toml",
                            ["--set", "structure.analysis.end_time=1.0",
                             "--set", "checkpoint.interval=0.5"], False),
    "mcneice_slab": ("cases/structure_mcneice_slab/case.toml", [], False),
    "plate_collapse": ("cases/structure_plate_collapse/case.toml", [], False),
    "plate_modes": ("cases/structure_plate_modes/case.toml", [], False),
    "plate_step": ("cases/structure_plate_step/case.toml",
                   ["--set", "checkpoint.interval=0.05"], False),
    "scordelis_lo": ("cases/structure_scordelis_lo/case.toml", [], False),
    "nonlinear_restart": ("tests/integration/nonlinear_restart/case.toml",
                          ["--set", "checkpoint.interval=0.01"], False),
}

SKIP = {"log.txt", "run_info.json"}
# Datasets of the old flat layout (formats 1-3) and where the participant layout keeps them.
MOVED = [(r"^run/next_checkpoint$", "loop/next_checkpoint"), (r"^run/(.*)$", r"{part}/outputs/\1")]
# The fluid loop's counters, which the flat layout also wrote (as defaults) for structure runs:
# a structure's output record keeps frame times and CSV rows only.
NOT_KEPT = {"structure": r"^run/(dt|dt_min|dt_max|next_frame|next_row|last_frame|last_row)$"}


def run(binary, case, args, out, threads):
    cmd = [str(binary), "run", str(ROOT / case), "-o", str(out), "--threads", str(threads),
           "--overwrite", *args]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} exited {r.returncode}:\n{r.stderr[-2000:]}")


def datasets(path):
    """{name: printed values} of every dataset of an HDF5 file."""
    listing = subprocess.run(["h5ls", "-r", str(path)], capture_output=True, text=True,
                             check=True).stdout
    out = {}
    for line in listing.splitlines():
        name, _, kind = line.partition(" ")
        if "Dataset" not in kind:
            continue
        name = name.lstrip("/")
        dump = subprocess.run(["h5dump", "-w", "0", "-m", "%.17g", "-d", name, str(path)],
                              capture_output=True, text=True, check=True).stdout
        out[name] = dump[dump.find("DATATYPE"):]  # not the DATASET line: it names the dataset
    return out


def compare_checkpoint(old, new, part):
    a, b = datasets(old), datasets(new)
    problems = []
    for name, values in a.items():
        if part in NOT_KEPT and re.match(NOT_KEPT[part], name):
            continue
        target = name
        for pattern, repl in MOVED:
            if target not in b:
                target = re.sub(pattern, repl.format(part=part), target)
        if target not in b:
            problems.append(f"{name}: not in the new checkpoint (as {target})")
        elif b[target] != values:
            problems.append(f"{name}: values differ")
    return problems


def last_lines_dropped(path, n):
    return path.read_text().splitlines()[:-n]


def compare_run(old_dir, new_dir, fluid, part):
    problems, compared = [], 0
    old_files = {p.relative_to(old_dir) for p in old_dir.rglob("*") if p.is_file()}
    new_files = {p.relative_to(new_dir) for p in new_dir.rglob("*") if p.is_file()}
    for rel in sorted(old_files ^ new_files):
        problems.append(f"{rel}: only in {'old' if rel in old_files else 'new'}")
    common = sorted(old_files & new_files)
    frames = {}
    for rel in common:
        if rel.suffix == ".vtp" and fluid:
            frames.setdefault(rel.parent, []).append(rel)
    last_frames = {max(v) for v in frames.values()}
    checkpoints = sorted(r for r in common if r.suffix == ".h5")
    for rel in common:
        if rel.name in SKIP or (fluid and rel in last_frames):
            continue
        a, b = old_dir / rel, new_dir / rel
        if rel.suffix == ".h5":
            if fluid and rel == checkpoints[-1]:
                continue
            problems += [f"{rel}: {p}" for p in compare_checkpoint(a, b, part)]
        elif rel.name == "resolved.toml":  # new keys with their defaults may be added
            missing = set(a.read_text().splitlines()) - set(b.read_text().splitlines())
            if missing:
                problems.append(f"{rel}: lines gone or changed: {sorted(missing)[:3]}")
        elif fluid and rel.suffix in (".csv", ".pvd"):
            drop = 1 if rel.suffix == ".csv" else 3  # a .pvd ends with its last entry and 2 tags
            if last_lines_dropped(a, drop) != last_lines_dropped(b, drop):
                problems.append(f"{rel}: differs before its last entry")
        elif not filecmp.cmp(a, b, shallow=False):
            problems.append(f"{rel}: differs")
        compared += 1
    return compared, problems


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--old", required=True, type=Path)
    ap.add_argument("--new", required=True, type=Path)
    ap.add_argument("--work", type=Path, default=ROOT / "build" / "compare")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--cases", default=",".join(CASES))
    ap.add_argument("--reuse-old", action="store_true", help="keep the old binary's outputs")
    o = ap.parse_args()
    failed = 0
    for name in o.cases.split(","):
        case, args, fluid = CASES[name]
        for threads in o.threads.split(","):
            tag = f"{name}-t{threads}"
            old_dir, new_dir = o.work / "old" / tag, o.work / "new" / tag
            if not (o.reuse_old and old_dir.is_dir()):
                run(o.old, case, args, old_dir, threads)
            run(o.new, case, args, new_dir, threads)
            compared, problems = compare_run(old_dir, new_dir, fluid,
                                             "fluid" if fluid else "structure")
            status = "identical" if not problems else f"{len(problems)} DIFFER"
            print(f"{tag}: {compared} files compared, {status}")
            for p in problems[:20]:
                print(f"    {p}")
            failed += bool(problems)
    print(f"{failed} runs differ" if failed else "all runs identical")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
