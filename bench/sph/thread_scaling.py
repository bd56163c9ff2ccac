#!/usr/bin/env python3
"""2-thread speed-up of the 3D dam-break benchmark, robust to this VM's minute-to-minute speed.

Runs bench_dambreak with 1 and 2 threads back to back, ROUNDS times per integrator, and prints
the median particle-steps/s of each thread count, the speed-up of the medians and the median of
the per-round ratios (each ratio compares two runs a few seconds apart).

Usage: bench/sph/thread_scaling.py BENCH_DAMBREAK [ROUNDS] [INTEGRATOR ...]
"""
import statistics
import subprocess
import sys


def rate(bench, threads, integrator):
    steps = "10" if integrator == "verlet" else "6"
    out = subprocess.run([bench, "--steps", steps, "--reps", "3", "--threads", str(threads),
                          "--integrator", integrator], capture_output=True, text=True, check=True)
    line = next(l for l in out.stdout.splitlines() if "particle-steps/s" in l)
    return float(line.split()[1])


def main():
    bench = sys.argv[1]
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    integrators = sys.argv[3:] or ["verlet", "symplectic", "predictor_corrector"]
    for integrator in integrators:
        one, two = [], []
        for _ in range(rounds):
            one.append(rate(bench, 1, integrator))
            two.append(rate(bench, 2, integrator))
        ratios = [b / a for a, b in zip(one, two)]
        print(f"{integrator}: 1 thread {statistics.median(one):.3e} "
              f"({min(one):.3e}-{max(one):.3e}), 2 threads {statistics.median(two):.3e} "
              f"({min(two):.3e}-{max(two):.3e}); speed-up of medians "
              f"{statistics.median(two) / statistics.median(one):.2f}x, median per-round ratio "
              f"{statistics.median(ratios):.2f}x ({min(ratios):.2f}-{max(ratios):.2f}), "
              f"{rounds} rounds", flush=True)


if __name__ == "__main__":
    main()
