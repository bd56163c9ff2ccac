#!/usr/bin/env python3
"""Cost per particle-step of the 3D dam-break benchmark against its size, robust to this VM's
minute-to-minute speed.

Runs bench_dambreak (Verlet, 1 thread) at the given scales back to back, ROUNDS times, and prints
for each scale the particles, the fluid share, the interactions per particle-step and the median
particle-steps/s, per particle and per fluid particle; then, for each scale, the median over the
rounds of its cost relative to the first scale's in the same round (runs a minute apart, so
mostly in one speed mode).

Usage: bench/sph/size_scaling.py BENCH_DAMBREAK [ROUNDS] [SCALE ...]   (default 0.29 1.17 4.7)
"""
import re
import statistics
import subprocess
import sys


def run(bench, scale):
    out = subprocess.run([bench, "--scale", scale, "--steps", "5", "--reps", "3", "--threads", "1",
                          "--integrator", "verlet"], capture_output=True, text=True,
                         check=True).stdout
    particles, fluid = map(int, re.search(r"particles (\d+) \((\d+) fluid", out).groups())
    rate = float(re.search(r"particle-steps/s ([0-9.e+]+)", out).group(1))
    per = int(re.search(r"both sides; (\d+) per particle-step", out).group(1))
    return particles, fluid, rate, per


def main():
    bench = sys.argv[1]
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    scales = sys.argv[3:] or ["0.29", "1.17", "4.7"]
    runs = {s: [] for s in scales}
    for _ in range(rounds):
        for s in scales:
            runs[s].append(run(bench, s))
    first = runs[scales[0]]
    for s in scales:
        particles, fluid, _, per = runs[s][0]
        rates = [r[2] for r in runs[s]]
        share = fluid / particles
        cost = [a[2] / r for a, r in zip(first, rates)]  # cost relative to the first scale
        fluid_cost = [c * (first[0][1] / first[0][0]) / share for c in cost]
        print(f"scale {s}: {particles} particles ({share:.1%} fluid), {per} interactions per "
              f"particle-step; particle-steps/s median {statistics.median(rates):.3e} "
              f"({min(rates):.3e}-{max(rates):.3e}), per fluid particle "
              f"{statistics.median(rates) * share:.3e}; cost per particle-step vs scale "
              f"{scales[0]}: median per-round {statistics.median(cost):.3f} "
              f"({min(cost):.3f}-{max(cost):.3f}), per fluid particle-step "
              f"{statistics.median(fluid_cost):.3f}, {rounds} rounds", flush=True)


if __name__ == "__main__":
    main()
