#!/usr/bin/env python3
"""Runs the example cases (shortened where long) and the integration cases with two seiche
binaries and compares every output file byte for byte: the check that a refactoring changed no
result. Checkpoints (HDF5) are compared dataset by dataset (h5dump, Debian's hdf5-tools), with
the datasets that moved between checkpoint layouts matched by name (see MOVED).

    scripts/compare_runs.py --old OLD_BIN --new NEW_BIN [--work DIR] [--threads 1,2]
                            [--cases NAME,...] [--reuse-old]

Not compared: log.txt and run_info.json (timestamps, wall times), the checkpoint envelope (root
attributes). case.toml (the case file as given) and resolved.toml are compared by their values,
not their comments (resolved.toml's header names the case file's path, and so the checkout):
they may gain keys (new keys with their defaults), never lose or change one, except by the
deliberate key change below. A fluid run's last step now lands on t_end (it used to pass it),
so for fluid cases the last frame, the last CSV row, the last .pvd entry and the last
checkpoint are left out and everything before them must be identical. Exit 0 when everything
compared is identical.

Deliberate key change: a structural transient (transient, nonlinear_transient) used to end at
[structure.analysis] end_time and write a frame every output_every steps and a CSV row every
step; it now ends at [run] t_end and writes every [output] frame_interval and csv_interval (the
fluid's keys), and a nonlinear static path's end_time and output_every lost their schema
defaults (1.0 and 10, still what an absent key means). The case files moved to the new keys
with the same cadence, so the old binary (which reads them too) gets the old keys on its command
line (OLD_ARGS). case.toml and resolved.toml may differ in those keys (moved_keys), and
resolved.toml only where both binaries read the same end and cadence from them
(structure_cadence).
"""
import argparse
import filecmp
import re
import subprocess
import sys
import tomllib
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
                            ["--set", "run.t_end=1.0", "--set", "checkpoint.interval=0.5"],
                            False),
    "mcneice_slab": ("cases/structure_mcneice_slab/case.toml", [], False),
    "plate_collapse": ("cases/structure_plate_collapse/case.toml", [], False),
    "plate_modes": ("cases/structure_plate_modes/case.toml", [], False),
    "plate_step": ("cases/structure_plate_step/case.toml",
                   ["--set", "checkpoint.interval=0.05"], False),
    "scordelis_lo": ("cases/structure_scordelis_lo/case.toml", [], False),
    "nonlinear_restart": ("tests/integration/nonlinear_restart/case.toml",
                          ["--set", "checkpoint.interval=0.01"], False),
}

# The old binary's arguments where they differ (the deliberate key change): the transients'
# end and frame cadence as [structure.analysis] end_time and output_every.
OLD_ARGS = {
    "cantilever_elcentro": ["--set", "structure.analysis.end_time=1.0",
                            "--set", "structure.analysis.output_every=20",
                            "--set", "checkpoint.interval=0.5"],
    "plate_step": ["--set", "structure.analysis.end_time=0.1",
                   "--set", "structure.analysis.output_every=25",
                   "--set", "checkpoint.interval=0.05"],
    "nonlinear_restart": ["--set", "structure.analysis.end_time=0.02",
                          "--set", "structure.analysis.output_every=5",
                          "--set", "checkpoint.interval=0.01"],
}
TRANSIENTS = {"transient", "nonlinear_transient"}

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


def flatten(value, path=""):
    """{dotted key path: value} of every leaf of a TOML document (arrays of tables by index)."""
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        items = ((f"[{i}]", v) for i, v in enumerate(value))
    else:
        return {path: value}
    out = {}
    for key, v in items:
        child = path + key if key.startswith("[") else f"{path}.{key}" if path else key
        out.update(flatten(v, child))
    return out


def structure_cadence(values, new):
    """(end, frames, rows) of a structure run as the old or the new binary reads its resolved
    case: a transient's end time and frame and row intervals [s]; a static path's end_time and
    output_every (no rows key)."""
    a = "structure.analysis."
    if values[a + "type"] in TRANSIENTS:
        dt = values[a + "dt"]
        if new:
            return (values["run.t_end"], values["output.frame_interval"],
                    values["output.csv_interval"])
        return values[a + "end_time"], values[a + "output_every"] * dt, dt
    return values.get(a + "end_time", 1.0), values.get(a + "output_every", 10), None


def moved_keys(values):
    """The keys of the deliberate key change a structure case may differ in."""
    if not any(k.startswith("structure.") for k in values):
        return set()
    keys = {"structure.analysis.end_time", "structure.analysis.output_every"}
    if values.get("structure.analysis.type") in TRANSIENTS:
        keys |= {"run.t_end", "output.frame_interval", "output.csv_interval"}
    return keys


def compare_case(old, new, resolved):
    """The values of case.toml or (`resolved`) resolved.toml, old against new (see above)."""
    if filecmp.cmp(old, new, shallow=False):
        return []
    a, b = (flatten(tomllib.loads(p.read_text())) for p in (old, new))
    problems, moved = [], moved_keys(a)
    if resolved and moved:
        before, after = structure_cadence(a, False), structure_cadence(b, True)
        if not all(x == y or abs(x - y) <= 1e-9 * abs(x) for x, y in zip(before, after)):
            problems.append(f"end and cadence {before} became {after}")
    changed = sorted(k for k in a if k not in moved and (k not in b or b[k] != a[k]))
    if changed:
        problems.append(f"values gone or changed: {changed[:3]}")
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
        elif rel.name in ("case.toml", "resolved.toml"):  # by values
            problems += [f"{rel}: {p}" for p in compare_case(a, b, rel.name == "resolved.toml")]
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
                run(o.old, case, OLD_ARGS.get(name, args), old_dir, threads)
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
