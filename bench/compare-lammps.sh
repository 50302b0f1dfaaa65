#!/usr/bin/env bash
# drumdem against LAMMPS on the same drum slice and cores (`make compare`).
#
# Installs Debian's `lammps` (and openmpi-bin) if `lmp` is missing; settles
# the scenario's slice with drumdem (cached) and writes it as a LAMMPS data
# file; then, in each of ROUNDS rounds and for 1 and 2 cores in turn, runs
# LAMMPS (GRANULAR: hertz/material + mindlin + tsuji, rotating region wall,
# bench/lammps/drum-slice.in; 2 cores = 2 MPI ranks), drumdem with the
# scenario's laws (Thornton + Mindlin-Deresiewicz) and drumdem with LAMMPS's
# laws (hertz + mindlin_no_slip), each from the same settled state, the same
# spin-up steps from rest and the same timed steps. Prints every run, the
# median rate of each, the ratios drumdem / LAMMPS of the medians and per
# round, and the machine's load average around each run.
#
# COMPARE_COPIES=k lays the settled slice end to end k times along the
# drum's axis in both codes (LAMMPS: `replicate 1 1 k`; drumdem: `bench
# --case large-drum --slice CASE --particles k n`): the same periodic long
# drum, for the rate per particle out of cache side by side.
#
# Environment: COMPARE_CASE (cascading-3d), COMPARE_STEPS (1000 timed),
# COMPARE_SPIN (8174), COMPARE_ROUNDS (3), COMPARE_COPIES (1),
# COMPARE_OUT (out/compare), DRUMDEM (build/drumdem), LMP (lmp). Smoke
# test of the whole chain:
#   COMPARE_CASE=cascading-3d-quick COMPARE_STEPS=200 COMPARE_SPIN=50 COMPARE_ROUNDS=1 bench/compare-lammps.sh
# Side by side at 10^6 spheres (20 slices; 1e6 x 8174 spin-up steps would
# take an hour a run):
#   COMPARE_COPIES=20 COMPARE_SPIN=100 COMPARE_STEPS=200 bench/compare-lammps.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
CASE=${COMPARE_CASE:-cascading-3d}
STEPS=${COMPARE_STEPS:-1000}
SPIN=${COMPARE_SPIN:-8174}
ROUNDS=${COMPARE_ROUNDS:-3}
COPIES=${COMPARE_COPIES:-1}
OUT=${COMPARE_OUT:-out/compare}
DRUMDEM=${DRUMDEM:-build/drumdem}
LMP=${LMP:-lmp}

if ! command -v "$LMP" >/dev/null || ! command -v mpirun >/dev/null; then
  echo "compare: installing Debian's lammps and openmpi-bin"
  sudo_=""; [ "$(id -u)" -ne 0 ] && sudo_=sudo
  $sudo_ apt-get update -qq && $sudo_ apt-get install -y -qq lammps openmpi-bin
fi
[ -x "$DRUMDEM" ] || { echo "compare: $DRUMDEM not built (make build)" >&2; exit 1; }
[[ "$COPIES" =~ ^[1-9][0-9]*$ ]] || { echo "compare: COMPARE_COPIES must be a whole number >= 1, not '$COPIES'" >&2; exit 1; }
mpi_flags=(-np 2)
[ "$(id -u)" -eq 0 ] && mpi_flags+=(--allow-run-as-root)
mkdir -p "$OUT"
runs="$OUT/runs.tsv"
: > "$runs"

echo "compare: $CASE x $COPIES, $SPIN spin-up steps then $STEPS timed, $ROUNDS round(s), $(nproc) cores"
echo "compare: settling (or loading the cached settle) and writing the LAMMPS data file"
"$DRUMDEM" bench --case "$CASE" --threads 2 --steps 1 --spin-steps 0 --lammps-data "$OUT/slice.data" >/dev/null
n=$(( $(awk '/ atoms$/ {print $1; exit}' "$OUT/slice.data") * COPIES ))
drumdem_case=(--case "$CASE")
[ "$COPIES" -gt 1 ] && drumdem_case=(--case large-drum --slice "$CASE" --particles "$n")

load() { cut -d' ' -f1 /proc/loadavg; }
record() {  # round cores code rate load_before load_after
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >> "$runs"
  printf '  round %s  %s core(s)  %-22s %10.4g particle-steps/s  (load %s -> %s)\n' "$@"
}
run_lammps() {  # cores
  local launcher=() log="$OUT/lammps-$1.log"
  [ "$1" -eq 2 ] && launcher=(mpirun "${mpi_flags[@]}")
  (cd "$OUT" && OMP_NUM_THREADS=1 "${launcher[@]}" "$LMP" -var data slice.data -var nspin "$SPIN" \
     -var nsteps "$STEPS" -var copies "$COPIES" -in "$here/lammps/drum-slice.in" -log none > "$(basename "$log")" 2>&1) ||
    { echo "compare: LAMMPS failed, see $log" >&2; tail -5 "$log" >&2; exit 1; }
  # The last "Loop time" is the timed run's: "Loop time of T on P procs for S steps with N atoms".
  awk '/^Loop time of/ {t = $4; s = $9; a = $12} END {if (t > 0) printf "%.6g", a * s / t}' "$log"
}
run_drumdem() {  # cores [law options]
  local cores=$1; shift
  "$DRUMDEM" bench "${drumdem_case[@]}" --threads "$cores" --steps "$STEPS" --spin-steps "$SPIN" --json "$@" |
    python3 -c 'import json, sys; print(json.loads(sys.stdin.readline())["particle_steps_per_second"])'
}

for round in $(seq 1 "$ROUNDS"); do
  for cores in 1 2; do
    l0=$(load); r=$(run_lammps "$cores"); record "$round" "$cores" lammps "$r" "$l0" "$(load)"
    l0=$(load); r=$(run_drumdem "$cores"); record "$round" "$cores" drumdem "$r" "$l0" "$(load)"
    l0=$(load); r=$(run_drumdem "$cores" --normal hertz --tangential mindlin_no_slip)
    record "$round" "$cores" drumdem-hertz-noslip "$r" "$l0" "$(load)"
  done
done

python3 - "$runs" "$CASE" "$n" "$STEPS" "$COPIES" <<'PY' | tee "$OUT/summary.txt"
import statistics, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
case, n, steps, copies = sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])
if copies > 1: case += f" laid end to end {copies} times"
rate = {}
for rnd, cores, code, r, l0, l1 in rows:
    rate.setdefault((int(cores), code), {})[int(rnd)] = float(r)
loads = [float(x) for row in rows for x in row[4:6]]
print(f"\n{case}: {n} spheres, {steps} timed steps; load average {min(loads):.2f}-{max(loads):.2f} during the runs")
print(f"{'cores':>5} {'code':<22} {'median particle-steps/s':>24} {'/ LAMMPS':>9}  per round")
for cores in (1, 2):
    lam = rate.get((cores, "lammps"), {})
    for code in ("lammps", "drumdem", "drumdem-hertz-noslip"):
        r = rate.get((cores, code), {})
        if not r: continue
        med = statistics.median(r.values())
        ratio = med / statistics.median(lam.values()) if lam else float("nan")
        per = " ".join(f"{r[k] / lam[k]:.2f}" for k in sorted(r) if k in lam) if code != "lammps" else ""
        print(f"{cores:>5} {code:<22} {med:>24.4g} {ratio:>9.2f}  {per}")
PY
