#!/usr/bin/env python3
"""Compares the output folders of two runs of the same case (an old and a new seiche), byte for
byte: every CSV, .pvd, frame and copy of the case, and every checkpoint dataset by its values.

Usage: scripts/compare_outputs.py OLD_DIR NEW_DIR [--last-may-differ]

--last-may-differ: the runs' last step may differ (a fluid run now lands on t_end instead of
passing it): the last frame of each stream, the last row of each CSV and the checkpoints at the
last step are listed apart, and everything before them must still be identical; the last .pvd
entry and CSV row must then be at the same or an earlier time in NEW (t_end itself).

Checkpoints (.h5) are compared dataset by dataset (h5dump -b: the stored bytes) and by their root
attributes, apart from seiche_version. Datasets that moved are compared under their new names:
run/X of a fluid checkpoint is fluid/outputs/X, and the attribute csv_files (CSV names) is the
dataset fluid/outputs/csv_names. Datasets only NEW has are listed (deliberate additions).
log.txt and run_info.json hold wall times and are not compared.
Exit 0 when everything that must match does.
"""
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

old, new = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
last_may_differ = "--last-may-differ" in sys.argv[3:]
problems, notes = [], []
MOVED = {f"run/{n}": f"fluid/outputs/{n}" for n in
         ["next_frame", "next_row", "last_frame", "last_row", "dt", "dt_min", "dt_max",
          "frame_times", "csv_rows"]}
SKIPPED = {"log.txt", "run_info.json"}


def pvd_entries(path):
    return [(float(d.get("timestep")), d.get("file"))
            for d in ET.parse(path).getroot().iter("DataSet")]


def last_frames(folder):
    """The frame files of the last .pvd entry of each stream."""
    return {e[-1][1] for p in folder.glob("*.pvd") if (e := pvd_entries(p))}


def compare_pvd(rel):
    a, b = pvd_entries(old / rel), pvd_entries(new / rel)
    if not last_may_differ:
        return a == b
    ok = len(a) == len(b) and a[:-1] == b[:-1] and b[-1][0] <= a[-1][0]
    if ok and a[-1] != b[-1]:
        notes.append(f"{rel}: last entry t = {a[-1][0]!r} -> {b[-1][0]!r}")
    return ok


def compare_csv(rel):
    a = (old / rel).read_text().splitlines()
    b = (new / rel).read_text().splitlines()
    if not last_may_differ:
        return a == b
    ok = len(a) == len(b) and a[:-1] == b[:-1]
    if ok and a[-1] != b[-1]:
        ok = float(b[-1].split(",")[0]) <= float(a[-1].split(",")[0])
        notes.append(f"{rel}: {len(a) - 2} rows identical, last row t = {a[-1].split(',')[0]} "
                     f"-> {b[-1].split(',')[0]}")
    return ok


def h5_datasets(path):
    out = subprocess.run(["h5ls", "-r", str(path)], capture_output=True, text=True).stdout
    return {l.split()[0].lstrip("/") for l in out.splitlines() if "Dataset" in l}


def h5_bytes(path, name):
    with tempfile.NamedTemporaryFile() as f:
        subprocess.run(["h5dump", "-d", "/" + name, "-b", "LE", "-o", f.name, str(path)],
                       capture_output=True, check=True)
        return pathlib.Path(f.name).read_bytes()


def h5_attribute(path, name):
    out = subprocess.run(["h5dump", "-a", "/" + name, str(path)], capture_output=True,
                         text=True).stdout
    return out.split("DATA {", 1)[-1] if "DATA {" in out else None


def csv_names_dataset(path, name):
    return h5_bytes(path, name).decode()


def h5_differences(rel):
    """What differs between the two checkpoints (empty: the same values)."""
    a, b = old / rel, new / rel
    da, db = h5_datasets(a), h5_datasets(b)
    renamed = {n: MOVED[n] if MOVED.get(n) in db else n for n in da}
    differences = []
    for name in sorted(da):
        target = renamed[name]
        if target not in db:
            differences.append(f"{name} missing in NEW (as {target})")
        elif h5_bytes(a, name) != h5_bytes(b, target):
            differences.append(f"{name} differs" if name == target else
                               f"{name} differs (NEW {target})")
    added = sorted(db - set(renamed.values()))
    for attr in ["format", "case", "input_files"]:
        if h5_attribute(a, attr) != h5_attribute(b, attr):
            differences.append(f"attribute {attr} differs")
    old_names = h5_attribute(a, "csv_files")
    if old_names is not None and "fluid/outputs/csv_names" in db:
        added.remove("fluid/outputs/csv_names")
        # h5dump prints the names one a line, indented after the first
        inner = old_names.split('"')[1] if '"' in old_names else ""
        names = "\n".join(line.strip() for line in inner.split("\n"))
        if names != csv_names_dataset(b, "fluid/outputs/csv_names"):
            differences.append("attribute csv_files differs (NEW fluid/outputs/csv_names)")
    if added:
        notes.append(f"{rel}: only in NEW: {', '.join(added)}")
    return differences


def compare(rel):
    if rel.suffix == ".pvd":
        return compare_pvd(rel)
    if rel.suffix == ".csv":
        return compare_csv(rel)
    if rel.suffix == ".h5":
        differences = h5_differences(rel)
        problems.extend(f"{rel}: {d}" for d in differences)
        return not differences
    return (old / rel).read_bytes() == (new / rel).read_bytes()


files = sorted(p.relative_to(old) for p in old.rglob("*") if p.is_file())
files_new = {p.relative_to(new) for p in new.rglob("*") if p.is_file()}
lasts = last_frames(old) | last_frames(new) if last_may_differ else set()
checkpoints = sorted(f for f in files if f.suffix == ".h5")
last_checkpoints = {checkpoints[-1]} if last_may_differ and checkpoints else set()
same = 0
for rel in files:
    if rel.name in SKIPPED:
        continue
    if rel not in files_new:
        if str(rel) in lasts or rel in last_checkpoints:
            notes.append(f"{rel}: only in OLD (the last step's)")
        else:
            problems.append(f"{rel}: missing in NEW")
        continue
    if str(rel) in lasts:
        equal = (old / rel).read_bytes() == (new / rel).read_bytes()
        notes.append(f"{rel}: the last frame, {'identical' if equal else 'differs'}")
        continue
    if rel in last_checkpoints:
        differences = h5_differences(rel)
        notes.append(f"{rel}: the last step's checkpoint, "
                     f"{'differs in ' + ', '.join(differences) if differences else 'identical'}")
        continue
    if compare(rel):
        same += 1
    elif rel.suffix != ".h5":
        problems.append(f"{rel}: differs")
for rel in sorted(files_new - set(files)):
    if rel.name in SKIPPED:
        continue
    (notes if str(rel) in lasts or rel.suffix == ".h5" else problems).append(
        f"{rel}: only in NEW")
print(f"{old} vs {new}: {same} files identical (CSV, .pvd: all but the last row / entry)"
      if last_may_differ else f"{old} vs {new}: {same} files identical")
for n in notes:
    print("  note:", n)
for p in problems:
    print("  FAIL:", p)
sys.exit(1 if problems else 0)
