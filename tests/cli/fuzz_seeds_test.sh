#!/usr/bin/env bash
# The fuzz seed corpora of checkpoint bytes and run directories are of this
# build's formats (docs/reliability.md): a seed of an older checkpoint,
# frame or monitor format is refused at its version line, so the fuzzer
# would explore nothing behind it. Regenerates the seeds with
# fuzz/make_seeds.sh and compares what carries the formats: each
# checkpoint's magic and version, each run.toml's version keys and the
# monitors.csv header.
#
# usage: fuzz_seeds_test.sh PATH/TO/drumdem SOURCE_DIR
set -euo pipefail
drumdem=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d "${TMPDIR:-/tmp}/drumdem-seeds.XXXXXX")
trap 'rm -rf "$work"' EXIT
"$src/fuzz/make_seeds.sh" "$drumdem" "$work" > /dev/null

stale=0
fail() { echo "stale fuzz seed: $1 (rerun fuzz/make_seeds.sh build/drumdem and commit fuzz/corpus)"; stale=1; }
for f in "$work"/checkpoint/*.chk; do
  seed="$src/fuzz/corpus/checkpoint/$(basename "$f")"
  [[ -f $seed ]] || { fail "$(basename "$f") missing"; continue; }
  cmp -s -n 23 "$f" "$seed" || fail "$seed: checkpoint header $(od -A n -t u4 -j 19 -N 4 "$seed") differs from this build's"
done
keys() { grep -E '^(checkpoint_version|frames_version|format|version) =' "$1"; }
monitors_header() { awk '/^====$/ { part++; next } part == 2 && !done { print; done = 1 }' "$1"; }
for f in "$work"/run_directory/*.txt; do
  seed="$src/fuzz/corpus/run_directory/$(basename "$f")"
  [[ -f $seed ]] || { fail "$(basename "$f") missing"; continue; }
  [[ "$(keys "$f")" == "$(keys "$seed")" ]] || fail "$seed: run.toml versions differ"
  [[ "$(monitors_header "$f")" == "$(monitors_header "$seed")" ]] || fail "$seed: monitors.csv columns differ"
done
n=$(find "$work/checkpoint" "$work/run_directory" -type f | wc -l)
[[ $stale == 0 ]] && echo "fuzz seeds: $n files of this build's formats"
exit $stale
