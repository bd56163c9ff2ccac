#!/usr/bin/env python3
"""cases/westergaard_dam (a rigid dam face with Westergaard's added mass under El Centro 1940
N-S, structure only), shortened to the record's first 2.5 s (its peak, 0.31882 g at 2.04 s, is
in).

1. `seiche check` reports the added mass of the face set "xmin": 7/12 rho H^2 b = 145.833 kg
   (rho = 1000 kg/m^3, H = 0.5 m, b = 1 m; Westergaard 1933 eq. 36 integrated) within 1e-4,
   its resultant at 0.4 H above the base within 1e-4 (the quadrature's error, 2e-6, test_fem_loads).
2. The run: the hydrodynamic base shear, total reaction Fx minus the column's own inertia
   m_s a_g(t) (rigid: its absolute acceleration is a_g), is 7/12 rho H^2 b a_g(t) at every row
   within 1e-3 of the peak (the column's modes are above 5 kHz: a quasi-static response; what
   is left is the ringing of those unresolved modes, excited by the kinks of the record's
   piecewise-linear a_g and damped by HHT alpha = -0.1: measured 4.4e-4), and its peak within
   1e-4 of 7/12 rho H^2 b max|a_g| (measured 1e-7).

    check_westergaard_dam.py SEICHE SOURCE_DIR WORK_DIR
"""
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, sys.argv[2] + "/cases/westergaard_dam")
from cli_checks import SOURCE, check, finish, fresh, run  # noqa: E402
import numpy as np  # noqa: E402
import plot  # noqa: E402  (cases/westergaard_dam/plot.py: the histories)

CASE = SOURCE / "cases/westergaard_dam/case.toml"
ADDED = 7.0 / 12.0 * 1000.0 * 0.5**2 * 1.0

r = run("check", str(CASE))
log = r.stdout + r.stderr
check(r.returncode == 0, f"seiche check exits 0 (got {r.returncode}: {log[-600:]})")
m = re.search(r'Westergaard added mass on "xmin": ([0-9.e+-]+) kg.*\(([0-9.]+) H\)', log)
check(m is not None, f"seiche check reports the added mass ({log[-600:]})")
if m:
    check(abs(float(m.group(1)) / ADDED - 1) < 1e-4, f"added mass {m.group(1)} kg = {ADDED:.6g} kg")
    check(abs(float(m.group(2)) / 0.4 - 1) < 1e-4, f"resultant at {m.group(2)} H = 0.4 H")

out = fresh("westergaard_dam")
r = run("run", str(CASE), "-o", str(out), "--threads", "1", "--quiet", "--set", "run.t_end=2.5")
check(r.returncode == 0, f"the run exits 0 (got {r.returncode}: {r.stderr[-600:]})")
if r.returncode == 0:
    t, ag, shear, hydro = plot.histories(out)
    peak_ag = np.abs(ag).max()
    err = np.abs(hydro - ADDED * ag).max()
    check(err < 1e-3 * ADDED * peak_ag,
          f"hydrodynamic base shear = 7/12 rho H^2 b a_g(t): max error {err:.3g} N "
          f"(peak {ADDED * peak_ag:.6g} N)")
    peak = np.abs(hydro).max()
    check(abs(peak / (ADDED * peak_ag) - 1) < 1e-4,
          f"peak hydrodynamic base shear {peak:.6g} N = 7/12 rho H^2 b max|a_g| "
          f"= {ADDED * peak_ag:.6g} N (max|a_g| = {peak_ag:.4g} m/s^2)")
    check(abs(peak_ag / (0.31882 * 9.80665) - 1) < 1e-9,
          f"max |a_g| {peak_ag:.6g} m/s^2 = the record's 0.31882 g (at 2.04 s)")
finish()
