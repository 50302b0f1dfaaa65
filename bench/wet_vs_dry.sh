#!/usr/bin/env bash
# Instructions per step for the dry and the wet contact laws, and the dry
# ones with EPSD rolling resistance, on the same settled bed (bench/wet_vs_dry.cpp), by callgrind, one thread: each case
# runs twice, for S1 and S2 steps, and the difference of the totals over
# S2 - S1 is the cost of one step (loading the bed and the first step cancel).
# Valgrind has no AVX-512: use a build with -DDRUMDEM_ARCH=x86-64-v3.
# usage: bench/wet_vs_dry.sh [build dir] [particles] [S1] [S2] [gamma]
set -euo pipefail
build=${1:-build}; n=${2:-2000}; s1=${3:-20}; s2=${4:-70}; gamma=${5:-0.1}
exe=$build/bench/drumdem_wet_vs_dry
"$exe" dry "$n" 1 > /dev/null  # settle and cache the bed outside valgrind
total() {  # laws steps -> instructions of the whole run
  OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$1" "$n" "$2" "$gamma" 2>&1 |
    awk '/I *refs:/ {gsub(",", "", $NF); print $NF}'
}
for laws in ${LAWS:-dry hertz wet epsd}; do
  a=$(total "$laws" "$s1"); b=$(total "$laws" "$s2")
  echo "$laws: $(( (b - a) / (s2 - s1) )) instructions per step ($n particles, gamma $gamma J/m^2 for wet)"
done
