#!/usr/bin/env bash
# `make fuzz`: build the libFuzzer targets with clang (ASan + UBSan) in
# FUZZ_BUILD and run each for FUZZ_SECONDS (default 60), or until it has
# executed FUZZ_RUNS inputs when that is set (FUZZ_RUNS=1000000 with a large
# FUZZ_SECONDS gives the million executions per target of
# docs/reliability.md), on a working copy
# of its seed corpus (fuzz/corpus/<target>; the repo's copy is not touched).
# A crash, leak, timeout or out-of-memory input is left in
# FUZZ_BUILD/artifacts/<target>/; copy it to fuzz/regressions/<target>/, fix
# the bug, and `make test` replays it from then on. The last lines of each
# target's log (executions, exec/s) are printed at the end.
#
# usage: scripts/fuzz.sh [target...]   (default: scenario checkpoint run_directory)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FUZZ_BUILD:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
runs=${FUZZ_RUNS:--1}
jobs=${JOBS:-2}
targets=("$@")
(( ${#targets[@]} )) || targets=(scenario checkpoint run_directory)

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DDRUMDEM_FUZZ=ON
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]/#/fuzz_}"

status=0
for t in "${targets[@]}"; do
  work="$build/corpus/$t" artifacts="$build/artifacts/$t/"
  mkdir -p "$work" "$artifacts"
  echo "fuzz_$t: $seconds s (log $build/fuzz_$t.log)"
  # -timeout: a unit slower than 20 s is a hang; -rss_limit_mb: 2 GB is out of memory.
  if ! OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "$build/fuzz/fuzz_$t" "$work" "fuzz/corpus/$t" -max_total_time="$seconds" -runs="$runs" -timeout=20 -rss_limit_mb=2048 \
      -artifact_prefix="$artifacts" -print_final_stats=1 > "$build/fuzz_$t.log" 2>&1; then
    echo "fuzz_$t FOUND A FAILURE: see $build/fuzz_$t.log and $artifacts" >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::average_exec_per_sec|^stat::peak_rss_mb" "$build/fuzz_$t.log" || true
done
exit $status
