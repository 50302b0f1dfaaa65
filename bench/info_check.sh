#!/bin/bash
# drumdem info's expected run time against the run's wall time, on two
# threads: `info --settle` (the settled bed, cached), then the whole run.
# Usage: bench/info_check.sh [SCENARIO ...]  (names in scenarios/, or files;
# default: the quick drum scenarios). DRUMDEM: the binary (build/drumdem).
# Prints one line per scenario: estimate, wall time, error, load.
set -euo pipefail
cd "$(dirname "$0")/.."
D=${DRUMDEM:-build/drumdem}
list=("$@")
[ ${#list[@]} -gt 0 ] || list=(cascading-3d-quick rolling-2d-quick granulator-3d-quick lab-drum-rolling-quick regime-2d-20-quick)
out=$(mktemp -d)
for sc in "${list[@]}"; do
  f=$sc; [ -f "$f" ] || f=scenarios/$sc.toml
  est=$("$D" info --settle --threads 2 --json "$f" |
    python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["expected_run_time_s"], d["expected_run_time_is_lower_bound"])')
  t0=$(date +%s.%N)
  "$D" run "$f" --threads 2 --quiet --out "$out/$(basename "$f" .toml)" > /dev/null
  t1=$(date +%s.%N)
  python3 - "$sc" $est "$t0" "$t1" "$(cut -d' ' -f1 /proc/loadavg)" <<'PY'
import sys
sc, est, lower, t0, t1, load = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4]), float(sys.argv[5]), sys.argv[6]
took = t1 - t0
print(f"{sc}: estimated {est:.1f} s{' (lower bound)' if lower == 'True' else ''}, took {took:.1f} s, "
      f"error {100 * (est - took) / took:+.0f} %, load {load}")
PY
done
rm -rf "$out"
