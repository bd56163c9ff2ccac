#!/usr/bin/env python3
"""One row of the headline case's results table (README.md) from a run folder.

Usage: /usr/bin/python3 cases/dambreak_plate/summarise.py RUN_DIR [RUN_DIR ...]

Per run: the wall time (run_info.json); the first contact, the passes per coupling step and the
peak total fluid force |F| and its time (over every fluid sub-step: log.txt, the coupler's
summary); the impulse, the trapezoidal integral of the total force's normal component Fx
(towards the plate's dry side) over coupling.csv's rows (csv_interval), and the least Fx
(negative: a pull); the peak |ux| of the plate centre (y = 0.6, z = 0.75 m) and of the middle of
its free edge (y = 0.6, z = 1.5 m; structure_nodes.csv); over the structure's frames
(frame_interval) the largest von Mises stress at any element centre (either face) and its time;
and from the last frame the largest equivalent plastic strain (any Gauss point) and the plastic
zone: the elements with plastic strain, their share of the plate's area and where they lie
(element centres, y and z).
"""
import csv
import json
import math
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy

CENTRE = (0.6, 0.75)  # (y, z) of the plate centre
FREE_EDGE = (0.6, 1.5)  # the middle of the free top edge


def table(path):
    with open(path) as f:
        r = csv.reader(f)
        header = next(r)
        return header, [[float(x) for x in row] for row in r]


def read_frame(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(str(path))
    r.Update()
    return r.GetOutput()


def cell_array(grid, name):
    a = grid.GetCellData().GetArray(name)
    return vtk_to_numpy(a) if a is not None else None


def frames(run):
    root = ET.parse(run / "structure.pvd").getroot()
    return [(float(d.get("timestep")), run / d.get("file")) for d in root.iter("DataSet")]


def node_column(header, grid, point):
    """The ux column of structure_nodes.csv whose node lies at (y, z) = point."""
    x = vtk_to_numpy(grid.GetPoints().GetData())
    ids = [int(m.group(1)) for h in header if (m := re.match(r"ux_(\d+)", h))]
    best = min(ids, key=lambda n: math.hypot(x[n, 1] - point[0], x[n, 2] - point[1]))
    return header.index(f"ux_{best} [m]")


def force_history(run):
    header, rows = table(run / "coupling.csv")
    t = [r[0] for r in rows]
    fx = [r[1] for r in rows]  # along the plate's normal, towards its dry side
    impulse = sum(0.5 * (fx[i] + fx[i + 1]) * (t[i + 1] - t[i]) for i in range(len(t) - 1))
    return impulse, min(fx)


def last(pattern, text):
    """The last match of `pattern` in `text` (a restarted run's log holds a summary per part)."""
    found = list(re.finditer(pattern, text))
    return found[-1] if found else None


def log_figures(run):
    text = (run / "log.txt").read_text()
    contact = last(r"first contact of the fluid with the structure at t = ([0-9.]+) s", text)
    passes = last(r"implicit, ([0-9.]+) passes per step", text)
    peak = last(r"peak total force \(([-0-9.e+]+), ([-0-9.e+]+), ([-0-9.e+]+)\) N at t = "
                r"([0-9.]+) s", text)
    force = (math.sqrt(sum(float(peak.group(i)) ** 2 for i in (1, 2, 3))), float(peak.group(4))) \
        if peak else (float("nan"), float("nan"))
    return (float(contact.group(1)) if contact else float("nan"),
            float(passes.group(1)) if passes else 1.0, force)


def stresses(run):
    """Largest von Mises stress over the frames and its time; the last frame's plastic zone."""
    vm_max, vm_t, last = 0.0, 0.0, None
    for t, path in frames(run):
        g = read_frame(path)
        for face in ("stress_vm_top", "stress_vm_mid", "stress_vm_bot"):
            a = cell_array(g, face)
            if a is not None and a.size and a.max() > vm_max:
                vm_max, vm_t = float(a.max()), t
        last = g
    eps = cell_array(last, "equivalent_plastic_strain")
    zone = {"eps_max": 0.0, "elements": 0, "share": 0.0, "y": None, "z": None}
    if eps is None:
        return vm_max, vm_t, zone
    sizes = vtk.vtkCellSizeFilter()
    sizes.SetInputData(last)
    sizes.Update()
    area = vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Area"))
    centres = vtk.vtkCellCenters()
    centres.SetInputData(last)
    centres.Update()
    c = vtk_to_numpy(centres.GetOutput().GetPoints().GetData())
    plastic = [e for e in range(len(eps)) if eps[e] > 0.0]
    zone["eps_max"] = float(eps.max())
    zone["elements"] = len(plastic)
    zone["share"] = float(sum(area[e] for e in plastic) / area.sum())
    if plastic:
        zone["y"] = (min(c[e, 1] for e in plastic), max(c[e, 1] for e in plastic))
        zone["z"] = (min(c[e, 2] for e in plastic), max(c[e, 2] for e in plastic))
    return vm_max, vm_t, zone


def summarise(run):
    info = json.loads((run / "run_info.json").read_text())
    contact, passes, (peak, peak_t) = log_figures(run)
    impulse, pull = force_history(run)
    header, nodes = table(run / "structure_nodes.csv")
    first = read_frame(frames(run)[0][1])
    centre = node_column(header, first, CENTRE)
    edge = node_column(header, first, FREE_EDGE)
    w_centre = max(abs(r[centre]) for r in nodes)
    w_edge = max(abs(r[edge]) for r in nodes)
    vm, vm_t, zone = stresses(run)
    wall = info["wall_time_s"]
    print(f"{run}: status {info['status']}, wall {int(wall // 60)} min {wall % 60:02.0f} s, "
          f"passes per step {passes:.2f}")
    print(f"  first contact {contact:.3f} s; peak |F| {peak:.4g} N at {peak_t:.3f} s; "
          f"impulse {impulse:.4g} N s to t = {nodes[-1][0]:g} s; least Fx {pull:.4g} N")
    print(f"  peak |ux| centre {w_centre:.4g} m, free edge {w_edge:.4g} m")
    print(f"  max von Mises {vm / 1e6:.4g} MPa at t = {vm_t:.2f} s (frames)")
    print(f"  plastic strain max {zone['eps_max']:.4g}, {zone['elements']} elements "
          f"({zone['share']:.1%} of the plate)" +
          (f" at y {zone['y'][0]:.2f}..{zone['y'][1]:.2f} m, z {zone['z'][0]:.2f}.."
           f"{zone['z'][1]:.2f} m (element centres)" if zone["y"] else ""))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for arg in sys.argv[1:]:
        summarise(pathlib.Path(arg))
