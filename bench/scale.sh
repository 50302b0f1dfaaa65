#!/usr/bin/env bash
# The rate per particle, memory per particle and list rebuild time against
# N (`make scale`; docs/performance.md, "Scale"): `drumdem bench --case
# large-drum --particles N` lays the settled cascading-3d slice (50,000
# spheres, cached after its first settle) end to end along a long drum, so
# every size has the same local bed; N rounds to whole slices. The smallest
# long drum is one slice; SCALE_BED adds the settled bed on a floor (its own
# DEM settle, cached) at the sizes listed there, for N below a slice.
#
# Environment: SCALE_SLICE (cascading-3d), SCALE_SIZES ("50000 100000 1000000 4000000"), SCALE_BED
# ("10000 100000"; "" to skip), SCALE_THREADS (2), SCALE_STEPS (timed steps;
# default 200 at 4e6, 500 at 1e6, 1000 below), SCALE_SPIN (spin-up steps,
# default 2000), SCALE_REPEATS (runs of each size, alternating with the
# others: default 3 below 10^6 spheres, whose rows time a few seconds and
# move with the host, 1 above), SCALE_OUT (out/scale), DRUMDEM (build/drumdem).
# The table gives each size's median rate with the range of its runs.
# Memory: 4e6 spheres need about 4e6 x peak B/particle (7 GB at 1,650 B).
set -euo pipefail
SLICE=${SCALE_SLICE:-cascading-3d}
SIZES=${SCALE_SIZES:-50000 100000 1000000 4000000}
BED=${SCALE_BED-10000 100000}
THREADS=${SCALE_THREADS:-2}
SPIN=${SCALE_SPIN:-2000}
OUT=${SCALE_OUT:-out/scale}
DRUMDEM=${DRUMDEM:-build/drumdem}
[ -x "$DRUMDEM" ] || { echo "scale: $DRUMDEM not built (make build)" >&2; exit 1; }
mkdir -p "$OUT"
rows="$OUT/rows.jsonl"
: > "$rows"
steps_for() {
  if [ -n "${SCALE_STEPS:-}" ]; then echo "$SCALE_STEPS"
  elif [ "$1" -ge 2000000 ]; then echo 200
  elif [ "$1" -ge 500000 ]; then echo 500
  else echo 1000; fi
}
echo "scale: $THREADS thread(s), load $(cut -d' ' -f1-3 /proc/loadavg)"
repeats_for() {
  if [ -n "${SCALE_REPEATS:-}" ]; then echo "$SCALE_REPEATS"
  elif [ "$1" -ge 1000000 ]; then echo 1
  else echo 3; fi
}
most=1
for n in $BED $SIZES; do r=$(repeats_for "$n"); [ "$r" -gt "$most" ] && most=$r; done
# Round by round, so that a slow minute of the host falls on one run of
# each size rather than on every run of one.
for round in $(seq "$most"); do
  for n in $BED; do
    [ "$round" -le "$(repeats_for "$n")" ] || continue
    echo "scale: round $round, bed $n"
    "$DRUMDEM" bench --case bed --particles "$n" --threads "$THREADS" --steps "$(steps_for "$n")" --json >> "$rows"
  done
  for n in $SIZES; do
    [ "$round" -le "$(repeats_for "$n")" ] || continue
    echo "scale: round $round, large-drum $n"
    "$DRUMDEM" bench --case large-drum --slice "$SLICE" --particles "$n" --threads "$THREADS" \
      --steps "$(steps_for "$n")" --spin-steps "$SPIN" --json >> "$rows"
  done
done
echo "scale: done, load $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$rows" <<'PY' | tee "$OUT/table.txt"
import json, sys
from statistics import median
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
sizes = {}  # (case, N) -> its runs, in the order the sizes first ran
for r in rows:
    sizes.setdefault((r["case"], r["particles"]), []).append(r)
print(f"{'case':<11} {'N':>9} {'thr':>3} {'steps':>5} {'runs':>4} {'p-steps/s':>10} {'range (M)':>13} {'vs first':>8} "
      f"{'arrays B/p':>10} {'peak B/p':>9} {'contacts/p':>10} {'rebuild s':>10} {'rebuild ns/p':>12}")
first = {}
for (case, n), runs in sizes.items():
    rates = [r["particle_steps_per_second"] for r in runs]
    rate = median(rates)
    base = first.setdefault(case, rate)
    r = min(runs, key=lambda r: abs(r["particle_steps_per_second"] - rate))  # the median run's other figures
    rebuild = median(x["seconds_per_rebuild"] for x in runs)
    per = rebuild / n * 1e9 if r["rebuilds"] else float("nan")
    span = f"{min(rates) / 1e6:.2f}-{max(rates) / 1e6:.2f}"
    print(f"{case:<11} {n:>9} {r['threads']:>3} {r['steps']:>5} {len(runs):>4} {rate:>10.4g} {span:>13} "
          f"{rate / base:>8.2f} {r['bytes_per_particle']:>10.0f} {r['peak_rss_bytes_per_particle']:>9.0f} "
          f"{r['contacts_per_particle']:>10.2f} {rebuild:>10.4g} {per:>12.1f}")
PY
