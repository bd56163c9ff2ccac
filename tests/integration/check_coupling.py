#!/usr/bin/env python3
"""The coupled fluid-structure runs (src/coupling/) end to end, and their bad inputs.

Usage: check_coupling.py SEICHE_EXECUTABLE SOURCE_DIR WORK_DIR

Case cases/coupled_hydrostatic_2d: a still water column H = 0.2 m on a clamped aluminium strip,
0.3 s simulated. Reference: a clamped strip under the uniform pressure q = rho g H,
w = q L^4 / (384 D) = 0.876 mm at mid-span (Timoshenko & Woinowsky-Krieger, Theory of plates and
shells, 1959, cylindrical bending; nu = 0, so D = E t^3 / 12 is the beam's EI per width).
- implicit scheme (Aitken), static start under the fluid's initial load (initial_load =
  "equilibrium"), both load transfers:
  * particle_forces (the SPH forces on the interface particles: the column's weight by
    momentum balance): the mean deflection over t = 0.1 .. 0.3 s within 3% of the analytic
    value and of the structure alone (measured +0.4%); at t = 0 within 3% (-2.0%: the
    boundary's initial hydrostatic density);
  * pressure (the wall pressure at the Gauss points): at t = 0 within 0.5% of the structure
    alone (the fluid's initial wall pressure integrates to rho g H: +0.01%), then the mean
    within 6% (the wall pressure settles +3.5..4.7% over the column's weight next to a dynamic
    boundary: the sampling's bias, the subject of the wall-pressure issue; mDBC +5..7%);
    the two transfers within 6% of each other;
  * shepard_pressure (the kernel-sum normalised pressure at the Gauss points, the reference
    model's): at t = 0 within 5% of the structure alone (measured -3.4%: the fluid half of the
    kernel is centred above the face, at a smaller depth), then the mean within 3% of the
    analytic value (measured +0.5%);
  * particle_forces under mDBC (fluid.boundary.condition = "mdbc": the interface particles'
    ghost points from the strip's wet-face normals): the mean within 3% (measured +0.5%), and
    the interface particles' pressure (ghost interpolation in the water in front of the strip)
    within 10% of rho g (H - z) (measured +5%);
  each with its largest excursion below 2x the static value, and
  the total fluid force on the strip within 40% of q L b = 392 N at every coupling step after
  0.05 s (the water column rings with the strip);
- the structure alone (static) under the `hydrostatic` load of the same column: within 1% of
  the analytic deflection (shear deformation of the 10 mm shell adds ~1e-4), and the coupled
  mean (particle forces) within 3% of it;
- explicit scheme (zero start, wall pressure), same coupling step (1 ms, ~6 fluid steps): the
  staggered scheme is unstable
  at this added-mass ratio (rho_f H / (rho_s t) = 7.4, docs/theory-coupling.md): the work of
  the fluid on the strip grows past 10 J and the deflection past 2x the static value, while
  the implicit run stays below 1 J;
- the explicit run's interface moves more than dp/10 in a coupling step: a warning naming the
  element, the point and the time; with displacement_check = "stop" the run ends (exit 3);
- the dry side of a strip thinner than the interface layers (tests/integration/coupled_cases/
  dry_side.toml): water falling beside its back stays outside the layers, the wet column in
  front of the wet face, over 0.3 s; on the same strip in the explicit scheme, the automatic
  reduction of the coupling step (displacement_check = "reduce") keeps every coupling step
  within a tight limit with outputs at the whole steps;
- the implicit scheme's end-of-step load holds the strip with a 4 ms coupling step where the mean
  over the sub-steps (half a step late) rings;
- staggered interface layers (fluid.boundary.staggered): the same mean deflection;
- the static start of a nonlinear (corotational) strip: at t = 0 as the linear one, no step load;
- the same strip meshed with hex20 bricks (cases/coupled_hydrostatic_2d/bricks.toml): coupled
  within 3% of the same mesh alone under the hydrostatic load, and of the analytic deflection;
- a thin elasto-plastic strip under a 2D dam break (tests/integration/coupled_cases/
  plastic_strip.toml: nonlinear_transient, J2, corotational, implicit): the first contact
  converges, the strip yields at its foot (plastic strain largest there, decreasing upwards),
  no element-centre stress beyond the hardened yield stress;
- SIGINT in the middle of a coupling step (explicit scheme), then --restart latest: every CSV,
  .pvd and frame byte-identical to the uninterrupted run (one thread);
- bad inputs (exit 2, at the key's file:line:column): a wall name the fluid does not have, a
  wet face set the mesh does not have, a static structural analysis, a coupling step that is
  not a multiple of a fixed fluid dt, a wet face on the wrong side or away from the wall, a fluid
  block that overlaps the structure, a Westergaard added mass on the wet faces, and [coupling]
  without a [structure].
"""
import csv
import shutil

from cli_checks import SOURCE, WORK, check, finish, fresh, interrupt, run, same_outputs

CASE = str(SOURCE / "cases" / "coupled_hydrostatic_2d" / "case.toml")
W_STATIC = 1962.0 * 1.0**4 / (384.0 * 7.0e10 * 0.01**3 / 12.0)  # 0.876 mm


def rows(path):
    with open(path) as f:
        r = csv.reader(f)
        next(r)
        return [[float(x) for x in row] for row in r]


def coupled_run(name, *sets):
    out = fresh(name)
    p = run("run", CASE, "-o", str(out), "--set", "run.t_end=0.3", *sets)
    check(p.returncode == 0, f"{name}: exit {p.returncode}: {p.stderr[-800:]}")
    coupled_run.log = p.stderr
    return out


def deflection(out):
    """(t, mid-span deflection) rows and the mean deflection over t >= 0.1 s."""
    w = [(r[0], -r[3]) for r in rows(out / "structure_nodes.csv")]
    late = [d for t, d in w if t >= 0.1]
    return w, sum(late) / max(len(late), 1)


def check_implicit(name, out, tolerance):
    w, mean = deflection(out)
    print(f"{name}: mean mid-span deflection {mean * 1e3:.4f} mm, analytic {W_STATIC * 1e3:.4f} "
          f"mm ({mean / W_STATIC - 1:+.2%}), largest {max(d for _, d in w) * 1e3:.4f} mm")
    check(abs(mean / W_STATIC - 1.0) < tolerance, f"{name}: mean deflection {mean} vs {W_STATIC}")
    check(max(d for _, d in w) < 2.0 * W_STATIC, f"{name}: deflection beyond 2x static")
    history = rows(out / "coupling.csv")
    forces = [-r[3] for r in history if r[0] >= 0.05]
    check(forces and all(abs(f / 392.4 - 1.0) < 0.4 for f in forces),
          f"{name}: total force outside 392 N +- 40%: {min(forces)}..{max(forces)}")
    check(history[-1][4] < 1.0, f"{name}: work of the fluid {history[-1][4]} J")
    check(all(1 <= r[9] <= 20 for r in history[1:]), f"{name}: iterations column")
    return w, mean


implicit = coupled_run("implicit")
w, mean = check_implicit("implicit, particle forces", implicit, 0.03)
# mDBC: the interface particles' normals and surface distances come from the structure's wet face
# (its SampledSurface at set-up, the interface's motion after), so that their ghost points lie in
# the water in front of the strip: the column's weight carried as under DBC (measured +0.5%).
mdbc = coupled_run("mdbc", "--set", "fluid.boundary.condition=\"mdbc\"")
check_implicit("implicit, particle forces, mDBC", mdbc, 0.03)
# Staggered boundary layers ([fluid.boundary] staggered = true): the interface's second layer at
# the cell corners like the rigid walls' (measured +0.45% of analytic, as unstaggered).
staggered = coupled_run("staggered", "--set", "fluid.boundary.staggered=true")
check("interface (wet face set \"top\" of the structure), 200 particles in 2 layers" in
      coupled_run.log and "staggered, motion external" in coupled_run.log,
      "staggered: the interface's layers are not reported staggered")
check_implicit("implicit, particle forces, staggered layers", staggered, 0.03)


def interface_pressures(out):
    """(z, pressure) of the strip's interface particles (below its wet face z = 0, away from the
    end walls) in the last boundary frame."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(str(sorted((out / "boundary").glob("boundary_*.vtp"))[-1]))
    r.Update()
    x = vtk_to_numpy(r.GetOutput().GetPoints().GetData())
    p = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("pressure"))
    return [(x[i, 2], float(p[i])) for i in range(len(p)) if x[i, 2] < 0.0 and 0.1 < x[i, 0] < 0.9]


# Their pressure is the water's, extrapolated from the ghost points to the particles: within 10%
# of rho g (H - z) (measured +5%: the column compressed by its own weight); a ghost point on the
# dry side of the strip would read no water (0 Pa).
layers = interface_pressures(mdbc)
ratio = sum(p for _, p in layers) / sum(1000.0 * 9.81 * (0.2 - z) for z, _ in layers)
print(f"mDBC: the interface particles' mean pressure {ratio:.3f} x rho g (H - z) "
      f"({len(layers)} particles)")
check(len(layers) > 100 and abs(ratio - 1.0) < 0.1, f"mDBC interface pressure {ratio} x hydrostatic")
by_pressure = coupled_run("by_pressure", "--set", "coupling.loads=\"pressure\"")
w_p, mean_p = check_implicit("implicit, wall pressure", by_pressure, 0.06)
check(abs(mean_p / mean - 1.0) < 0.06, f"the two load transfers disagree: {mean_p} vs {mean}")
by_shepard = coupled_run("by_shepard", "--set", "coupling.loads=\"shepard_pressure\"")
w_s, mean_s = check_implicit("implicit, Shepard pressure", by_shepard, 0.03)

def structure_alone(case, wet_set, name):
    """The mid-span deflection of the case's structure alone under the hydrostatic load of the
    same column (type = "hydrostatic", level 0.2 m on the wet face z = 0): a static analysis."""
    alone_case = WORK / f"{name}.toml"
    text = open(case).read()
    structure = text[text.index("[structure.materials"):text.index("[coupling]")]
    structure = structure.replace('type = "transient"', 'type = "static"')
    alone_case.parent.mkdir(parents=True, exist_ok=True)
    alone_case.write_text('version = 1\n' + structure + '\n[[structure.loads]]\n'
                          f'type = "hydrostatic"\nset = "{wet_set}"\nlevel = 0.2\n')
    alone = fresh(name)
    p = run("run", str(alone_case), "-o", str(alone))
    check(p.returncode == 0, f"{name}: exit {p.returncode}: {p.stderr[-600:]}")
    return -rows(alone / "structure_nodes.csv")[-1][3]


w_alone = structure_alone(CASE, "top", "structure_alone")
print(f"structure alone under the hydrostatic load: {w_alone * 1e3:.4f} mm "
      f"({w_alone / W_STATIC - 1:+.3%} of analytic); coupled mean {mean / w_alone - 1:+.2%} of it")
check(abs(w_alone / W_STATIC - 1.0) < 0.01, f"structure alone {w_alone} vs analytic {W_STATIC}")
check(abs(mean / w_alone - 1.0) < 0.03, f"coupled mean {mean} vs structure alone {w_alone}")
for name, rows_w, tolerance in (("particle forces", w, 0.03), ("wall pressure", w_p, 0.005),
                                ("Shepard pressure", w_s, 0.05)):
    w_start = rows_w[0][1]
    print(f"{name}: at t = 0 (static start under the fluid's initial load) {w_start * 1e3:.4f} mm "
          f"({w_start / w_alone - 1:+.3%} of the structure alone)")
    check(abs(w_start / w_alone - 1.0) < tolerance, f"{name}: static start {w_start} vs {w_alone}")

# The implicit scheme's load at the step's end (implicit_load = "end", the default) against its
# mean over the fluid's sub-steps ("mean": half a step late): with a coupling step of 4 ms (19
# fluid steps) the mean lets the strip ring with a growing amplitude (measured 0.730-1.020 mm over
# 0.1-0.5 s, -17%..+16% of the structure alone, and it keeps growing), the end load holds it
# within 6% (measured -3.1%..+3.7%): the lag of the mean load feeds energy into the coupled mode.
def long_step(name, load):
    out = coupled_run(name, "--set", "structure.analysis.dt=4.0e-3", "--set",
                      "output.csv_interval=4.0e-3", "--set", "output.frame_interval=0.1",
                      "--set", "run.t_end=0.5", "--set", f"coupling.implicit_load=\"{load}\"")
    return [d for t, d in deflection(out)[0] if t >= 0.1]


w_end, w_mean = long_step("long_step_end", "end"), long_step("long_step_mean", "mean")
print(f"4 ms coupling step: end load {min(w_end) * 1e3:.4f}..{max(w_end) * 1e3:.4f} mm, mean load "
      f"{min(w_mean) * 1e3:.4f}..{max(w_mean) * 1e3:.4f} mm (alone {w_alone * 1e3:.4f} mm)")
check(all(abs(d / w_alone - 1.0) < 0.06 for d in w_end), "4 ms, end load: not within 6%")
check(any(abs(d / w_alone - 1.0) > 0.12 for d in w_mean),
      "4 ms, mean load: expected the lag's growing oscillation (beyond 12%)")

# The static start of a nonlinear structure (nonlinear_transient, corotational): the strip in
# static equilibrium under the fluid's initial load (f_int(u) = f(0) in 10 load increments) at
# t = 0 within 1% of the linear static start (measured -0.5%: the clamped strip's membrane
# stiffening), and no step load after it: the deflection over 0.15 s within 10% of the structure
# alone (measured 0.834-0.905 mm against 0.877; a zero start overshoots to 1.46 mm).
nonlinear_start = fresh("nonlinear_static_start")
p = run("run", CASE, "-o", str(nonlinear_start), "--set", "run.t_end=0.15", "--set",
        "structure.analysis.type=\"nonlinear_transient\"", "--set",
        "structure.nonlinear.kinematics=\"corotational\"", "--set", "structure.analysis.alpha=-0.05",
        "--set", "structure.nonlinear.monitor=false")
check(p.returncode == 0, f"nonlinear static start: exit {p.returncode}: {p.stderr[-600:]}")
w_nl = [d for _, d in deflection(nonlinear_start)[0]]
print(f"nonlinear static start: {w_nl[0] * 1e3:.4f} mm at t = 0 ({w_nl[0] / w[0][1] - 1:+.2%} of "
      f"the linear one), {min(w_nl) * 1e3:.4f}..{max(w_nl) * 1e3:.4f} mm over 0.15 s")
check(abs(w_nl[0] / w[0][1] - 1.0) < 0.01, f"nonlinear static start {w_nl[0]} vs {w[0][1]}")
check(all(abs(d / w_alone - 1.0) < 0.1 for d in w_nl), "nonlinear static start: a step load")

# The same strip meshed with quadratic bricks (bricks.toml: 20 hex20 along the span, one across
# and one through the thickness, the wet face set their top faces "zmax"): the interface particles
# come out of the brick faces, the load goes to the bricks' face nodes. Reference: the same mesh
# alone under the hydrostatic load, coupled within 3% (the tolerance; measured +0.1%),
# and the analytic 0.876 mm within 3% (measured -0.6%: hex20 through one layer in bending).
BRICKS = str(SOURCE / "cases" / "coupled_hydrostatic_2d" / "bricks.toml")
bricks = fresh("bricks")
p = run("run", BRICKS, "-o", str(bricks), "--set", "run.t_end=0.3")
check(p.returncode == 0, f"bricks: exit {p.returncode}: {p.stderr[-800:]}")
_, mean_bricks = deflection(bricks)
w_bricks_alone = structure_alone(BRICKS, "zmax", "bricks_alone")
print(f"bricks: coupled mean {mean_bricks * 1e3:.4f} mm ({mean_bricks / W_STATIC - 1:+.2%} of "
      f"analytic), alone {w_bricks_alone * 1e3:.4f} mm (coupled {mean_bricks / w_bricks_alone - 1:+.2%})")
check(abs(mean_bricks / w_bricks_alone - 1.0) < 0.03,
      f"bricks: coupled {mean_bricks} vs alone {w_bricks_alone}")
check(abs(mean_bricks / W_STATIC - 1.0) < 0.03, f"bricks: coupled {mean_bricks} vs {W_STATIC}")

explicit = coupled_run("explicit", "--set", "coupling.scheme=\"explicit\"", "--set",
                       "coupling.initial_load=\"zero\"", "--set", "coupling.loads=\"pressure\"")
hx = rows(explicit / "coupling.csv")
wx = [-r[3] for r in rows(explicit / "structure_nodes.csv")]
print(f"explicit: work {hx[-1][4]:.3g} J, largest deflection {max(wx) * 1e3:.3f} mm")
check(hx[-1][4] > 10.0 and max(wx) > 2.0 * W_STATIC,
      f"explicit: expected the added-mass instability (work {hx[-1][4]} J)")
# Its interface moves by more than dp/10 in a coupling step: warned with the element, the point
# and the time; with displacement_check = "stop" the run ends there (exit 3).
check("more than coupling.max_displacement * dp" in coupled_run.log and "at element" in coupled_run.log,
      "explicit: no displacement warning")
stopped = fresh("stopped")
p = run("run", CASE, "-o", str(stopped), "--set", "run.t_end=0.3", "--set",
        "coupling.displacement_check=\"stop\"", "--set", "coupling.scheme=\"explicit\"",
        "--set", "coupling.initial_load=\"zero\"", "--set", "coupling.loads=\"pressure\"")
check(p.returncode == 3 and "more than coupling.max_displacement * dp" in p.stderr,
      f"displacement_check = stop: exit {p.returncode}: {p.stderr[-400:]}")


# A stop in the middle of a coupling step (explicit: the loop's steps are the fluid's sub-steps)
# and a restart continue the run bit for bit (one thread).
short = ["--set", "run.t_end=0.2", "--set", "coupling.scheme=\"explicit\"", "--threads", "1"]
whole = fresh("restart_whole")
p = run("run", CASE, "-o", str(whole), *short)
check(p.returncode == 0, f"restart reference: exit {p.returncode}: {p.stderr[-400:]}")
parts = fresh("restart_parts")
code, err = interrupt([CASE, "-o", str(parts), *short], parts, "fluid/fluid_000002.vtp")
check(code == 130 and "interrupted at t" in err, f"SIGINT: exit {code}: {err[-400:]}")
p = run("run", CASE, "-o", str(parts), *short, "--restart", "latest")
check(p.returncode == 0, f"restart: exit {p.returncode}: {p.stderr[-400:]}")
same_outputs(whole, parts, "coupled restart")


# The dry side of a plate thinner than the interface layers (coupled_cases/dry_side.toml): water
# falling beside the back of a 20 mm strip whose two layers reach x = 0.27 m stays outside them
# (measured x >= 0.278 m), the wet column stays in front of the wet face x = 0.25 m (<= 0.244 m).
def fluid_positions(out):
    """Per frame, {id: x} of the fluid particles."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    frames = []
    for f in sorted((out / "fluid").glob("fluid_*.vtp")):
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(str(f))
        r.Update()
        x = vtk_to_numpy(r.GetOutput().GetPoints().GetData())[:, 0]
        ids = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("id"))
        frames.append(dict(zip(ids.tolist(), x.tolist())))
    return frames


dry_out = fresh("dry_side")
p = run("run", str(SOURCE / "tests/integration/coupled_cases/dry_side.toml"), "-o", str(dry_out),
        "--threads", "1")
check(p.returncode == 0, f"dry side: exit {p.returncode}: {p.stderr[-400:]}")
frames = fluid_positions(dry_out)
dry = [i for i, x in frames[0].items() if x > 0.25]
wet = [i for i, x in frames[0].items() if x < 0.25]
dry_min = min(f[i] for f in frames for i in dry if i in f)
wet_max = max(f[i] for f in frames for i in wet if i in f)
print(f"dry side: closest to the strip x = {dry_min:.4f} m (layers end at 0.27 m); wet side "
      f"farthest x = {wet_max:.4f} m (wet face 0.25 m), {len(frames)} frames")
check(len(frames) > 10 and len(dry) == 100 and dry_min > 0.27, f"dry side entered the layers: {dry_min}")
check(wet_max < 0.25, f"wet side passed the wet face: {wet_max}")

# The automatic reduction of the coupling step in the explicit scheme, on the same strip with a
# limit of 0.0005 dp that its 1 ms steps exceed (up to 0.0018 dp: warned without the reduction):
# no coupling step moves the interface more than the limit (measured 0.00048 dp, in steps down
# to dt/4), the structure writes at its whole steps of 1 ms, coupling.csv ends at t_end, and the
# fluid's peak force on the stiff strip in coupling.csv (115.5 N, set by the surge, not by the
# strip's motion) stays within 1% of the unreduced run's (measured equal to 4 digits).
DRY_SIDE = str(SOURCE / "tests/integration/coupled_cases/dry_side.toml")
TIGHT = ["--set", "coupling.scheme=\"explicit\"", "--set", "coupling.max_displacement=0.0005"]
unreduced = fresh("dry_side_unreduced")
p = run("run", DRY_SIDE, "-o", str(unreduced), *TIGHT)
check(p.returncode == 0 and "more than coupling.max_displacement * dp" in p.stderr,
      f"explicit, limit 0.0005 dp: expected the displacement warning (exit {p.returncode})")
reduced = fresh("dry_side_reduced")
p = run("run", DRY_SIDE, "-o", str(reduced), *TIGHT, "--set",
        "coupling.displacement_check=\"reduce\"")
check(p.returncode == 0 and "warning" not in p.stderr and "taken in sub-steps" in p.stderr,
      f"explicit, reduce: exit {p.returncode}: {p.stderr[-600:]}")
hr, hu = rows(reduced / "coupling.csv"), rows(unreduced / "coupling.csv")
print(f"explicit, reduce: largest step displacement {max(r[6] for r in hr):.6f} dp, up to "
      f"{max(r[10] for r in hr):.0f} coupling steps in a structure step; peak Fx "
      f"{max(r[1] for r in hr):.2f} N against {max(r[1] for r in hu):.2f} N unreduced")
check(max(r[6] for r in hr) <= 0.0005 and max(r[10] for r in hr) > 1,
      "explicit, reduce: a coupling step beyond the limit, or none divided")
check(abs(max(r[1] for r in hr) / max(r[1] for r in hu) - 1.0) < 0.01,
      "explicit, reduce: peak force not within 1% of the unreduced run's")
t_rows = [r[0] for r in rows(reduced / "structure_energy.csv")]
check(len(t_rows) == len(hr) and all(abs(a - r[0]) < 1e-9 for a, r in zip(t_rows, hr)) and
      abs(hr[-1][0] - 0.3) < 1e-9,
      f"explicit, reduce: structure and coupling rows not at the same whole steps to t_end "
      f"({len(t_rows)} and {len(hr)} rows, the last at {hr[-1][0]})")


# A thin elasto-plastic strip under a 2D dam break (coupled_cases/plastic_strip.toml: J2 with a
# soft f_y = 10 MPa, corotational, implicit): the first contact (micronewtons, below the
# co-rotational residual's round-off scale) converges, and the surge yields the strip at its
# clamped foot: the foot element has the largest equivalent plastic strain, above 1e-3 (measured
# 5.6e-3 at 0.25 s), decreasing upwards; no element-centre von Mises stress beyond the hardened
# yield stress f_y + H eps_p,max (H = E E_t / (E - E_t)), the yielded foot's at least 0.8 f_y.
def structure_cells(out, names):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(str(sorted(out.glob("structure_*.vtu"))[-1]))
    r.Update()
    return [vtk_to_numpy(r.GetOutput().GetCellData().GetArray(n)).tolist() for n in names]


strip_out = fresh("plastic_strip")
p = run("run", str(SOURCE / "tests/integration/coupled_cases/plastic_strip.toml"), "-o",
        str(strip_out), "--threads", "1")
check(p.returncode == 0, f"plastic strip: exit {p.returncode}: {p.stderr[-600:]}")
if p.returncode == 0:
    eps, top, bot = structure_cells(strip_out, ["equivalent_plastic_strain", "stress_vm_top",
                                                "stress_vm_bot"])
    vm = [max(a, b) for a, b in zip(top, bot)]
    hardened = 1.0e7 + 2.0e11 * 8.74e8 / (2.0e11 - 8.74e8) * max(eps)
    print(f"plastic strip: equivalent plastic strain per element (foot up) "
          f"{', '.join(f'{e:.2e}' for e in eps)}; element-centre von Mises up to "
          f"{max(vm) / 1e6:.2f} MPa (hardened yield {hardened / 1e6:.2f} MPa)")
    check(len(eps) == 4 and eps[0] > 1e-3 and all(eps[k] >= eps[k + 1] for k in range(3)),
          f"plastic strip: plastic strain {eps}")
    check(max(vm) <= hardened * 1.001 and vm[0] >= 0.8e7, f"plastic strip: von Mises {vm}")


def refused(what, expected, *sets, case=CASE):
    out = fresh("bad")
    p = run("run", case, "-o", str(out), *sets)
    check(p.returncode == 2 and expected in p.stderr,
          f"{what}: exit {p.returncode}, stderr: {p.stderr[-600:]}")
    check(".toml:" in p.stderr, f"{what}: no file:line:column in {p.stderr[-300:]}")


refused("unknown wall", "the fluid has no wall named \"roof\"", "--set", "coupling.fluid_wall=\"roof\"")
refused("unknown face set", "wet", "--set", "coupling.wet_faces=\"wet\"")
refused("static analysis", "a coupled structure steps in time", "--set",
        "structure.analysis.type=\"static\"")
refused("dt not a multiple", "whole multiple of the fluid's fixed dt", "--set",
        "fluid.time.dt_fixed=1.5e-4")
refused("wrong side", "faces away from the fluid", "--set", "coupling.wet_faces=\"bottom\"",
        "--set", "structure.mesh.thickness=0.001", "--set",
        "structure.mesh.origin=[0.0, -0.1, -0.0005]")
refused("not touching", "does not touch the fluid", "--set",
        "structure.mesh.origin=[0.0, -0.1, -0.05]")
WORK.mkdir(parents=True, exist_ok=True)
overlapping = WORK / "overlapping_block.toml"
overlapping.write_text(open(CASE).read().replace("min = [0.0, 0.0, 0.0]\nmax = [1.0, 0.0, 0.2]",
                                                 "min = [0.0, 0.0, -0.05]\nmax = [1.0, 0.0, 0.2]"))
refused("block overlapping the structure", "this fluid block overlaps the structure", case=str(overlapping))
added_mass = WORK / "added_mass_on_wet_faces.toml"
text = open(CASE).read()
added_mass.write_text(text.replace("[coupling]", "[[structure.added_mass]]\nfaces = \"top\"\n"
                                   "water_level = 0.2\n\n[coupling]"))
refused("Westergaard added mass on the wet faces",
        "has an added mass ([[structure.added_mass]] on \"top\")", case=str(added_mass))
no_structure = WORK / "no_structure.toml"
text = open(CASE).read()
no_structure.write_text(text[:text.index("[structure.materials")] + "[coupling]\nwet_faces = \"top\"\nfluid_wall = \"floor\"\n")
p = run("check", str(no_structure))
check(p.returncode == 2 and "[coupling] couples a [fluid] and a [structure]" in p.stderr,
      f"coupling without structure: {p.returncode} {p.stderr[-300:]}")
finish()
