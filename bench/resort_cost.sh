#!/usr/bin/env bash
# Instructions and cache misses per step of the settled drum of SCENARIO in
# the order its settle left against cell order (bench/resort_cost.cpp), by
# callgrind with its cache simulation, one thread: each order runs for S1 and
# S2 steps, and the difference of the totals over S2 - S1 is one step's
# (loading, the re-sort and the first rebuild cancel). The settled drum must
# be in the scene cache (run `drumdem bench --case SCENARIO` once, or set
# DRUMDEM_SCENE_CACHE). Valgrind has no AVX-512: use a build with
# -DDRUMDEM_ARCH=x86-64-v3.
# usage: bench/resort_cost.sh BUILD_DIR [SCENARIO] [S1] [S2]
set -euo pipefail
build=$1; scenario=${2:-cascading-3d}; s1=${3:-3}; s2=${4:-8}
exe=$build/bench/drumdem_resort_cost
case $scenario in */*|*.toml) ;; *) scenario=$(dirname "$0")/../scenarios/$scenario.toml ;; esac
counts() {  # order steps -> "instructions D1-misses LL-misses" of the whole run
  OMP_NUM_THREADS=1 valgrind --tool=callgrind --cache-sim=yes --callgrind-out-file=/dev/null "$exe" "$scenario" "$1" "$2" 2>&1 |
    awk '/I *refs:/ {gsub(",", "", $NF); i=$NF} /D1  misses:/ {gsub(",", "", $4); d=$4} /LLd misses:/ {gsub(",", "", $4); l=$4} END {print i, d, l}'
}
for order in plain sorted; do
  "$exe" "$scenario" "$order" 1 > /dev/null
  read -r ia da la < <(counts "$order" "$s1")
  read -r ib db lb < <(counts "$order" "$s2")
  steps=$((s2 - s1))
  echo "$order: $(( (ib - ia) / steps )) instructions, $(( (db - da) / steps )) D1 misses, $(( (lb - la) / steps )) LL data misses per step"
done
