#!/usr/bin/env bash
# Instructions a particle-step (`make instructions`; docs/performance.md,
# "Instructions a particle-step"): a count that does not move with the host,
# for comparing two builds of the step where timings on a shared machine
# swing by a fifth from one minute to the next. Callgrind counts the
# instructions the step retires (`advance` and all it calls) in two runs of
# `drumdem bench --case CASE --threads 1` that differ only in their timed
# steps; the difference over N x the extra steps leaves out the settle, the
# spin-up, the first list build and the start. Valgrind does not run
# AVX-512, so the count is of an AVX2 build (x86-64-v3, four lanes where the
# default build has eight, with -g for the lines): it ranks where the
# instructions go and compares builds, it is not the default build's count.
#
# Environment: INSTR_CASE (rolling-2d-quick), INSTR_STEPS (300: the second
# run's timed steps, the first's a third of them), INSTR_SPIN (100),
# INSTR_BUILD (build-instr), INSTR_OUT (out/instructions), INSTR_TOP (25:
# source lines listed), INSTR_ARGS (more `bench` options, e.g. "--normal
# hertz --tangential mindlin_no_slip").
set -euo pipefail
CASE=${INSTR_CASE:-rolling-2d-quick}
STEPS=${INSTR_STEPS:-300}
SPIN=${INSTR_SPIN:-100}
BUILD=${INSTR_BUILD:-build-instr}
OUT=${INSTR_OUT:-out/instructions}
TOP=${INSTR_TOP:-25}
read -r -a ARGS <<<"${INSTR_ARGS:-}"  # words, as `bench` options
[[ "$STEPS" =~ ^[0-9]+$ && "$STEPS" -ge 3 ]] || { echo "instructions: INSTR_STEPS must be a whole number >= 3, not '$STEPS'" >&2; exit 1; }
[[ "$SPIN" =~ ^[0-9]+$ ]] || { echo "instructions: INSTR_SPIN must be a whole number, not '$SPIN'" >&2; exit 1; }

if ! command -v valgrind >/dev/null || ! command -v callgrind_annotate >/dev/null; then
  echo "instructions: installing Debian's valgrind"
  sudo_=""; [ "$(id -u)" -ne 0 ] && sudo_=sudo
  $sudo_ apt-get update -qq && $sudo_ apt-get install -y -qq valgrind
fi
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DDRUMDEM_ARCH=x86-64-v3 -DCMAKE_CXX_FLAGS=-g >/dev/null
cmake --build "$BUILD" -j "$(nproc)" --target drumdem >/dev/null
mkdir -p "$OUT"

# count STEPS: instructions retired over the whole bench run.
count() {
  local steps=$1 file="$OUT/callgrind-$1.out"
  valgrind --tool=callgrind --callgrind-out-file="$file" \
    "$BUILD/drumdem" bench --case "$CASE" --threads 1 --steps "$steps" --spin-steps "$SPIN" --json "${ARGS[@]}" \
    >"$OUT/bench-$steps.json" 2>"$OUT/valgrind-$steps.log"
  sed -n 's/^summary: *//p' "$file"
}
# The settled bed first, outside valgrind (cached), so that both counted
# runs load it.
"$BUILD/drumdem" bench --case "$CASE" --threads 1 --steps 1 --spin-steps 0 "${ARGS[@]}" >/dev/null
short=$((STEPS / 3))
a=$(count "$short")
b=$(count "$STEPS")
n=$(tail -1 "$OUT/bench-$STEPS.json" | python3 -c 'import json,sys; print(json.loads(sys.stdin.read())["particles"])')
contacts=$(tail -1 "$OUT/bench-$STEPS.json" | python3 -c 'import json,sys; print(json.loads(sys.stdin.read())["contacts_per_particle"])')
echo "instructions: $CASE, $n particles, $contacts contacts a particle, steps $short and $STEPS ($SPIN spin-up), one thread, AVX2 build"
python3 -c "print('instructions a particle-step: %.1f' % (($b - $a) / ($n * ($STEPS - $short))))"
# Where they go: each function's and source line's count in the longer run
# less the shorter's, a particle-step each.
for steps in "$short" "$STEPS"; do
  callgrind_annotate --inclusive=no --auto=yes --show-percs=no --threshold=100 "$OUT/callgrind-$steps.out" \
    2>/dev/null >"$OUT/annotated-$steps.txt"
done
python3 - "$OUT/annotated-$short.txt" "$OUT/annotated-$STEPS.txt" "$((n * (STEPS - short)))" "$TOP" <<'EOF'
import re, sys
from collections import Counter


def parse(path):
    functions, lines, source, section = Counter(), Counter(), "", None
    for row in open(path, errors="replace"):
        if row.startswith("-- Auto-annotated source:"):
            source = row.split(":", 1)[1].strip()
            if "/src/" in source:  # the build's relative path to the repository's file
                source = "src/" + source.rsplit("/src/", 1)[1]
            section = "source"
            continue
        if row.startswith("Ir") and section is None:
            section = "functions"
            continue
        m = re.match(r"^\s*([\d,]+)\s+(.*)$", row)
        if not m or section is None or "events annotated" in m.group(2):
            continue
        count, text = int(m.group(1).replace(",", "")), m.group(2).rstrip()
        if section == "functions" and "PROGRAM TOTALS" not in text:
            functions[re.sub(r"\s*\[/.*\]$", "", text.split(":", 1)[-1])[:110]] += count
        elif section == "source" and not text.lstrip().startswith("=>"):
            lines[(source, text.strip()[:90])] += count
    return functions, lines


(fa, la), (fb, lb) = parse(sys.argv[1]), parse(sys.argv[2])
scale, top = float(sys.argv[3]), int(sys.argv[4])
print("functions, a particle-step each:")
for name, count in sorted(((k, (fb[k] - fa[k]) / scale) for k in fb), key=lambda e: -e[1])[:12]:
    print("  %7.1f  %s" % (count, name))
print("source lines, a particle-step each:")
for (source, text), count in sorted(((k, (lb[k] - la[k]) / scale) for k in lb), key=lambda e: -e[1])[:top]:
    print("  %7.1f  %s: %s" % (count, source, text))
EOF
