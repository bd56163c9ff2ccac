#!/usr/bin/env bash
# Bounded fuzzing (issue 5): builds the libFuzzer targets of tests/fuzz (the `fuzz` preset: clang
# with ASan + UBSan + leak detection) and runs them side by side, each for SEICHE_FUZZ_SECONDS
# (default 60) from its seed corpus (tests/fuzz/corpus/TARGET) and dictionary. Exits non-zero on
# any crash, sanitizer report, leak, slow input (> 10 s) or out-of-memory (> 2 GB), and prints
# where the reproducer is.
#
#   scripts/fuzz.sh [TARGET...]          targets: case_file gmsh ground_motion (default: all)
#   SEICHE_FUZZ_SECONDS=600 scripts/fuzz.sh gmsh
#
# New inputs the fuzzer finds go to build/fuzz/runs/TARGET/corpus (kept between runs); failing
# inputs to build/fuzz/runs/TARGET/artifacts. A fixed bug's reproducer belongs in
# tests/fuzz/regressions/TARGET/, which every test build replays (test_fuzz_corpus).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh >/dev/null
seconds=${SEICHE_FUZZ_SECONDS:-60}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(case_file gmsh ground_motion); fi
for t in "${targets[@]}"; do
  if [ ! -d "tests/fuzz/corpus/$t" ]; then
    echo "fuzz: unknown target $t (have: $(ls tests/fuzz/corpus | tr '\n' ' '))" >&2
    exit 1
  fi
done

start=$(date +%s)
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)"
echo "fuzz: built in $(( $(date +%s) - start )) s; running ${targets[*]} for ${seconds} s each"

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
pids=()
for t in "${targets[@]}"; do
  run=build/fuzz/runs/$t
  mkdir -p "$run/corpus" "$run/artifacts"
  rm -f "$run"/artifacts/*
  dict=()
  if [ -f "tests/fuzz/$t.dict" ]; then dict=(-dict="tests/fuzz/$t.dict"); fi
  "build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 "${dict[@]}" -artifact_prefix="$run/artifacts/" \
    "$run/corpus" "tests/fuzz/corpus/$t" >"$run/log.txt" 2>&1 &
  pids+=($!)
done

failed=()
summary=()
for i in "${!targets[@]}"; do
  t=${targets[$i]}
  run=build/fuzz/runs/$t
  rc=0
  wait "${pids[$i]}" || rc=$?
  stats=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$run/log.txt" | tail -1 | tr -s ' \t' ' ' || true)
  if [ "$rc" -eq 0 ]; then
    summary+=("  $t: passed: ${stats:-no stats} (log: $run/log.txt)")
    continue
  fi
  failed+=("$t")
  summary+=("  $t: FAILED (exit $rc; log: $run/log.txt)")
  echo "---- $t: last lines of $run/log.txt"
  tail -n 60 "$run/log.txt"
  for a in "$run"/artifacts/*; do
    [ -e "$a" ] || continue
    echo "fuzz: $t reproducer: $a"
    echo "      rerun it: build/fuzz/fuzz_$t $a"
  done
done

echo "fuzz summary ($(( $(date +%s) - start )) s in all):"
printf '%s\n' "${summary[@]}"
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets ran ${seconds} s each without crashes, leaks or timeouts"
