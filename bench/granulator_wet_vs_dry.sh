#!/usr/bin/env bash
# Instructions per step of a wet, turning granulator bed against the same bed
# dry (bench/granulator_wet_vs_dry.cpp), by callgrind, one thread: each case
# runs twice, for S1 and S2 steps, and the difference of the totals over
# S2 - S1 is the cost of one step (loading and the first step cancel).
# CHECKPOINT: a checkpoint of SCENARIO's run after the spray has formed bonds
# (granulator-3d-quick: docs/granulation.md, "Speed of the wet bed").
# Valgrind has no AVX-512: use a build with -DDRUMDEM_ARCH=x86-64-v3.
# usage: bench/granulator_wet_vs_dry.sh BUILD_DIR SCENARIO CHECKPOINT [S1] [S2]
set -euo pipefail
build=$1; scenario=$2; checkpoint=$3; s1=${4:-10}; s2=${5:-40}
exe=$build/bench/drumdem_granulator_wet_vs_dry
total() {  # laws steps -> instructions of the whole run
  OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$scenario" "$checkpoint" "$1" "$2" 2>&1 |
    awk '/I *refs:/ {gsub(",", "", $NF); print $NF}'
}
for laws in thornton dry wet; do
  "$exe" "$scenario" "$checkpoint" "$laws" 1
  a=$(total "$laws" "$s1"); b=$(total "$laws" "$s2")
  echo "$laws: $(( (b - a) / (s2 - s1) )) instructions per step"
done
