#!/usr/bin/env python3
"""The case's one ground motion (top-level [[ground_motion]]): on the structure, on the fluid in
both frames, its inputs' warnings and errors; sloshing in a rigid 2D tank (cases/sloshing_2d),
shortened for CI (dp = 0.025 m instead of 0.02 m, shorter runs).

0. The structure: cases/structure_cantilever_elcentro (0.5 s) with its record moved to the top
   level writes byte for byte the files of its [[structure.ground_motion]] form; the same plate
   without supports under a harmonic ground motion follows the ground: its displacement relative
   to the ground is -d_g(t) of ground_motion.csv.
1. Forced, tank frame (case.toml, 4 s): ground_motion.csv holds the analytic motion (t = 0 row at
   rest, a = A sin(w t) after the ramp); the free-surface elevation 0.05 m from each wall is
   within 10% of Faltinsen's linear modal solution for the same ground acceleration (computed
   in cases/sloshing_2d/compare.py) in wave height (crest to trough), the highest crest's time within
   5% of a period.
2. Forced, absolute frame (frame = "absolute", 3 s): the walls move with the ground; the
   elevation and wall-pressure probes (fixed in the tank) agree with the tank-frame run; so they
   do with a vertical component added (coarse).
3. Free sloshing (free.toml, 7 s): after the excitation stops the water oscillates at the first
   linear sloshing frequency w1^2 = g k tanh(k h), k = pi / L, within 2%.
4. Restart: the absolute-frame case (coarse, 3 s) continued from its checkpoint at 1.5 s writes
   the uninterrupted run's probes, energies, ground motion and last frame byte for byte.
5. Bad input: a coarse record is warned about; a ground-motion error leaves nothing written.

    check_ground_motion.py SEICHE SOURCE_DIR WORK_DIR
"""
import csv
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

CI = ["--set", "fluid.dp=0.025"]


def check(ok, message):
    if not ok:
        sys.exit("FAILED: " + message)
    print("ok:", message)


def run(seiche, case, out, *extra, expect=0):
    r = subprocess.run([seiche, "run", str(case), "-o", str(out), "--overwrite", "--threads",
                        "1", "--quiet", *extra], capture_output=True, text=True, timeout=600)
    check(r.returncode == expect, f"{case.name} {' '.join(extra)} exits {expect} "
          f"(got {r.returncode}: {r.stderr[-800:]})")
    return r


def table(path):
    with path.open() as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def forced(seiche, source, work):
    case = source / "cases/sloshing_2d/case.toml"
    out = work / "forced"
    run(seiche, case, out, *CI, "--set", "run.t_end=4.0")
    head, gm = table(out / "ground_motion.csv")
    check(head == ["t [s]", "a1 [m/s^2]", "v1 [m/s]", "d1 [m]"], f"ground_motion.csv columns {head}")
    check(gm[0, 0] == 0.0 and not gm[0, 1:].any(), "ground_motion.csv: t = 0 row at rest")
    amplitude, f = 0.15, 0.676925  # case.toml
    late = gm[:, 0] >= 3.0  # after the 3 s ramp: a = A sin(w t) (harmonic.hpp)
    err = np.abs(gm[late, 1] - amplitude * np.sin(2 * math.pi * f * gm[late, 0])).max()
    check(err < 1e-8, f"ground_motion.csv: a = A sin(w t) after the ramp (max error {err:.2g})")
    _, s = table(out / "probes_surface.csv")
    check(np.allclose(s[:, 0], gm[: len(s), 0]), "probes_surface.csv rows at ground_motion.csv's")
    period = 2 * math.pi / compare.omega(1)
    for x, height, height_lin, t_crest, t_crest_lin in compare.wave_heights(out):
        # Reference: Faltinsen's linear modal solution of forced sloshing for the same a_g(t)
        # (compare.linear_elevation, derived in cases/sloshing_2d/README.md), the wave height
        # (highest crest to deepest trough): its first harmonic, which linear theory gives (the
        # second-order standing wave raises crests and flattens troughs alike, by about
        # (k a^2 / 4)(3 coth^3 kh - coth kh) = 7% of a here; the height cancels it).
        # Tolerance 10% (the issue's): the SPH fluid has numerical damping, 20 particles over
        # the depth, and the higher orders; measured in the README.
        rel = height / height_lin - 1.0
        check(abs(rel) < 0.10, f"wave height at x = {x} m: {height:.4f} m vs linear "
              f"{height_lin:.4f} m ({100 * rel:+.1f}%), within 10%")
        check(abs(t_crest - t_crest_lin) < 0.05 * period,
              f"  highest crest at t = {t_crest:.2f} s vs {t_crest_lin:.2f} s, within 5% of "
              f"T1 = {period:.3f} s")
    return out


def same_in_both_frames(absolute_run, relative_run):
    for name, unit in (("probes_surface.csv", "m"), ("probes_wall.csv", "Pa")):
        _, a = table(absolute_run / name)
        _, r = table(relative_run / name)
        r = r[: len(a)]
        check(np.allclose(a[:, 0], r[:, 0]), f"{name}: the same rows in both frames")
        for col in range(1, a.shape[1]):
            da, dr = a[:, col] - a[0, col], r[:, col] - r[0, col]
            scale = np.abs(dr).max()
            diff = np.abs(da - dr).max()
            # Reference: the two frames are the same motion seen from two frames (a Galilean
            # change plus the inertial body force -a_g(t)); the SPH sums see only relative
            # positions and velocities, so they differ only by the integrator's error in the
            # walls' d_g(t) (O(dt^2 a_g) a step) and rounding: 1e-3 of the response is far above
            # that (measured 3e-7 at dp = 0.02) and far below any error of frame or sign.
            check(diff < 1e-3 * scale, f"{name} column {col}: frames agree within "
                  f"{diff:.2g} {unit} (response {scale:.3g} {unit})")


def absolute(seiche, source, work, relative_run):
    case = source / "cases/sloshing_2d/case.toml"
    out = work / "absolute"
    run(seiche, case, out, *CI, "--set", "run.t_end=3.0", "--set", "fluid.frame=absolute")
    same_in_both_frames(out, relative_run)


def vertical(seiche, source, work):
    """The same with a vertical component added (3 Hz, 1 m/s^2: away from the parametric
    resonance at 2 f1), coarse: the frames agree for a_g,z and the gauges' d_g,z too."""
    text = (source / "cases/sloshing_2d/case.toml").read_text()
    folder = work / "vertical"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "case.toml").write_text(
        text.replace("[probes]", '[[ground_motion]]\ntype = "harmonic"\n'
                     'direction = [0.0, 0.0, 1.0]\namplitude = 1.0\nfrequency = 3.0\n'
                     'ramp = 0.5\n\n[probes]'))
    coarse = ["--set", "fluid.dp=0.05", "--set", "run.t_end=3.0"]
    run(seiche, folder / "case.toml", folder / "relative", *coarse)
    run(seiche, folder / "case.toml", folder / "absolute", *coarse,
        "--set", "fluid.frame=absolute")
    head, _ = table(folder / "relative" / "ground_motion.csv")
    check(len(head) == 7, f"ground_motion.csv: two components ({head})")
    same_in_both_frames(folder / "absolute", folder / "relative")


def free(seiche, source, work):
    out = work / "free"
    run(seiche, source / "cases/sloshing_2d/free.toml", out, *CI, "--set", "run.t_end=7.0")
    w, w1 = compare.free_frequency(out, after=2.5), compare.tabulated_omega(1)
    check(abs(compare.omega(1) / w1 - 1) < 1e-8, f"w1 = {w1} rad/s as tabulated in data/")
    # Reference: w1^2 = g k tanh(k h), k = pi / L: 5.3166 rad/s for L = 1, h = 0.5 (linear
    # potential theory; tabulated in cases/sloshing_2d/data/). Tolerance 2% (the issue's): weakly
    # compressible SPH adds a small dispersion error at 20 particles over the depth.
    rel = w / w1 - 1.0
    check(abs(rel) < 0.02, f"free sloshing at {w:.4f} rad/s vs w1 = {w1:.4f} rad/s "
          f"({100 * rel:+.2f}%), within 2%")


def bad_input(seiche, source, work):
    bad = source / "tests/integration/bad_cases"
    case = (bad / "ground_motion_record_shorter_refuse.toml").read_text()
    coarse = work / "coarse"
    coarse.mkdir(parents=True, exist_ok=True)
    (coarse / "coarse_record.csv").write_text("t,a\n0.0,0.0\n0.05,0.01\n0.1,0.0\n0.15,-0.01\n")
    (coarse / "case.toml").write_text(case.replace("valid_record.csv", "coarse_record.csv")
                                      .replace('after_end = "refuse"', 'after_end = "zero"'))
    r = subprocess.run([seiche, "check", str(coarse / "case.toml")], capture_output=True,
                       text=True, timeout=60)
    check(r.returncode == 0 and "coarser than 0.02 s" in r.stdout + r.stderr,
          "a record sampled every 0.05 s is warned about (exit 0)")
    check("before t_end = 1 s: no ground acceleration after it" in r.stdout + r.stderr,
          "a record shorter than the run, after_end = \"zero\": said so")
    out = work / "bad_run"
    shutil.rmtree(out, ignore_errors=True)
    run(seiche, bad / "ground_motion_axis_2d.toml", out, expect=2)
    check(not out.exists(), "a ground-motion error writes nothing (no output folder)")


def structure_top_level(seiche, source, work):
    case_dir = source / "cases/structure_cantilever_elcentro"
    text = (case_dir / "case.toml").read_text()
    moved = work / "cantilever"
    moved.mkdir(parents=True, exist_ok=True)
    shutil.copy(case_dir / "elcentro1940_ns.csv", moved)
    start = text.index("[[structure.ground_motion]]")
    end = text.index("[structure.analysis]")
    block = text[start:end].replace("[[structure.ground_motion]]",
                                    '[[ground_motion]]\ntype = "record"')
    (moved / "case.toml").write_text(text[:start] + text[end:] + "\n" + block)
    outs = []
    for name, case in (("structure_form", case_dir / "case.toml"),
                       ("top_level", moved / "case.toml")):
        out = work / name
        run(seiche, case, out, "--set", "run.t_end=0.5")
        outs.append(out)
    files = sorted(p.name for p in outs[0].glob("structure_*.csv"))
    check(len(files) >= 2, f"the structure writes its histories ({files})")
    for f in files:
        check((outs[0] / f).read_bytes() == (outs[1] / f).read_bytes(),
              f"{f}: the top-level [[ground_motion]] drives the structure as before")
    check((outs[1] / "ground_motion.csv").exists() and not (outs[0] / "ground_motion.csv").exists(),
          "ground_motion.csv with the top-level form")


def structure_free_harmonic(seiche, source, work):
    text = (source / "cases/structure_cantilever_elcentro/case.toml").read_text()
    text = text.replace("t_end = 31.2", "t_end = 0.5")
    start, end = text.index("[[structure.supports]]"), text.index("[structure.analysis]")
    motion = ('[[ground_motion]]\ntype = "harmonic"\ndirection = [0.0, 0.0, 1.0]\n'
              'amplitude = 2.0\nfrequency = 5.0\nramp = 0.2\n\n')
    text = text[:start] + motion + text[end:]
    text = text[:text.index("[structure.damping]")] + text[text.index("[structure.output]"):]
    folder = work / "free_plate"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "case.toml").write_text(text)
    out = folder / "out"
    r = run(seiche, folder / "case.toml", out)
    check("longer than the samples" not in r.stdout + r.stderr,
          "no coarse-step warning for an analytic motion (sampled finer than dt)")
    head, nodes = table(out / "structure_nodes.csv")
    _, gm = table(out / "ground_motion.csv")
    check(np.allclose(nodes[:, 0], gm[: len(nodes), 0]), "structure rows at ground_motion.csv's")
    uz, d = nodes[:, head.index("uz_80 [m]")], gm[: len(nodes), 3]
    # Reference: a structure without supports moves with the ground (rigid body): u = -d_g(t)
    # relative to it, d_g the exact displacement of the harmonic. Tolerance: the trapezoidal
    # rule's phase error (w dt)^2 / 12 per radian over w t radians (w = 2 pi 5 /s, dt = 1 ms,
    # t = 0.5 s: 1.3e-3 of the amplitude), times 1.5; measured 8.5e-4.
    err, scale = np.abs(uz + d).max(), np.abs(d).max()
    bound = 1.5 * (2 * math.pi * 5) * 0.5 * (2 * math.pi * 5 * 1e-3) ** 2 / 12
    check(err < bound * scale, f"free plate under a harmonic ground motion: u = -d_g within "
          f"{err / scale:.2g} of {scale:.3g} m (bound {bound:.2g})")


def restart(seiche, source, work):
    case = source / "cases/sloshing_2d/case.toml"
    sets = ["--set", "run.t_end=3.0", "--set", "fluid.dp=0.05", "--set",
            "output.frame_interval=0.5", "--set", "fluid.frame=absolute", "--set",
            "checkpoint.interval=1.5", "--set", "checkpoint.keep=3"]
    whole, cont = work / "restart_whole", work / "restart_continued"
    run(seiche, case, whole, *sets)
    shutil.rmtree(cont, ignore_errors=True)
    shutil.copytree(whole, cont)
    checkpoints = sorted((cont / "checkpoints").glob("checkpoint_*.h5"))
    check(len(checkpoints) == 2, f"checkpoints at 1.5 s and at the end ({len(checkpoints)})")
    checkpoints[-1].unlink()
    # What the uninterrupted run wrote after the checkpoint goes (rows after 1.5 s, the later
    # frames, the ground motion's history): the continued run must write it again.
    for name in ("probes_surface.csv", "probes_wall.csv", "energies.csv"):
        lines = (cont / name).read_text().splitlines(keepends=True)
        (cont / name).write_text("".join(lines[:1] + [x for x in lines[1:]
                                                      if float(x.split(",")[0]) <= 1.505]))
    (cont / "ground_motion.csv").unlink()
    for stream in ("fluid", "boundary"):
        for k in (4, 5, 6):
            (cont / stream / f"{stream}_{k:06d}.vtp").unlink()
    r = subprocess.run([seiche, "run", str(case), "-o", str(cont), "--threads", "1", "--quiet",
                        *sets, "--restart", "latest"], capture_output=True, text=True,
                       timeout=600)
    check(r.returncode == 0, f"restart from 1.5 s exits 0 ({r.stderr[-600:]})")
    for name in ("probes_surface.csv", "probes_wall.csv", "energies.csv", "ground_motion.csv",
                 "fluid.pvd", "fluid/fluid_000006.vtp", "boundary/boundary_000006.vtp"):
        check((whole / name).read_bytes() == (cont / name).read_bytes(),
              f"restart under a ground motion: {name} as the uninterrupted run's")


def main():
    seiche, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    sys.path.insert(0, str(source / "cases/sloshing_2d"))
    global compare
    import compare  # the case's theory and figures
    work.mkdir(parents=True, exist_ok=True)
    structure_top_level(seiche, source, work)
    structure_free_harmonic(seiche, source, work)
    bad_input(seiche, source, work)
    relative_run = forced(seiche, source, work)
    absolute(seiche, source, work, relative_run)
    vertical(seiche, source, work)
    free(seiche, source, work)
    restart(seiche, source, work)


main()
