#!/usr/bin/env bash
# Run directories (docs/run-directory.md): a settled bed starts other
# scenarios, the regime scenarios among them; `run` into a directory that
# holds a run changes nothing without --force and leaves no stale file with
# it; `resume` refuses another run's checkpoint, an edited scenario.toml and a
# second process; it needs neither the [initial] file nor trajectory.h5.
#
# usage: run_directory_test.sh PATH/TO/drumdem
set -euo pipefail
. "$(dirname "$0")/../support/cli_lib.sh"
repo=$(cd "$(dirname "$0")/../.." && pwd)

drumdem=$(realpath "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/drumdem-rundir.XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
run() { "$drumdem" "$@" --quiet; }
# expect_fail FRAGMENT COMMAND...: exit status 1, one line on stderr holding FRAGMENT.
expect_fail() {
  local fragment=$1 status=0
  shift
  "$@" > out.txt 2> err.txt || status=$?
  (( status == 1 )) || fail "$* exited $status, not 1: $(cat err.txt)"
  (( $(wc -l < err.txt) == 1 )) || fail "$*: $(wc -l < err.txt) lines on stderr: $(cat err.txt)"
  grep -qF -- "$fragment" err.txt || fail "$*: '$fragment' not in: $(cat err.txt)"
}
listing() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha1sum); }

# 1. A settled bed (resting on the wall) starts another scenario.
fixture settled-bed-2d bed.toml
run run bed.toml --out bed --threads 1
cp bed/final.chk bed.chk
fixture from-bed-2d from-bed.toml
run run from-bed.toml --out ref --threads 1
[[ -f ref/final.chk ]] || fail "the scenario started from the settled bed did not finish"
echo "ok   a settled bed starts another scenario"

# ... and the 2D regime scenarios (their rotate stage, shortened), as the thesis did.
for name in regime-2d-1-quick regime-2d-12-quick regime-2d-20-quick; do
  sed -e '/^\[fill\]/,/^seed/c [initial]\ncheckpoint = "bed.chk"' \
      -e '/^\[\[stage\]\]/,$d' -e '/^\[output\]/,/^$/d' "$repo/scenarios/$name.toml" > "$name.toml"
  speed=$(sed -n '/name = "rotate"/,$p' "$repo/scenarios/$name.toml" | grep -m1 '^drum_speed' | sed 's/#.*//')
  printf '[[stage]]\nname = "rotate"\nduration = 0.005\n%s\n' "$speed" >> "$name.toml"
  run run "$name.toml" --out "$name" --threads 1 || fail "$name from the settled bed"
  [[ -f "$name/final.chk" ]] || fail "$name from the settled bed did not finish"
done
echo "ok   regime-2d-1/12/20-quick start from the settled bed"

# A 3D scenario refuses the 2D bed.
sed -e 's/^dimension = 2/dimension = 3/' -e 's/^centre = \[0.077, 0.077\]/centre = [0.077, 0.077]\nlength = 0.01/' \
  from-bed.toml > from-bed-3d.toml
expect_fail "holds a 2D state; this scenario is 3D" "$drumdem" run from-bed-3d.toml --out bed3d --quiet
echo "ok   a 3D scenario refuses a 2D bed"

# 2. A second `run` into a run's directory: nothing changes without --force.
before=$(listing ref)
expect_fail "holds a run" "$drumdem" run from-bed.toml --out ref --quiet
[[ "$(listing ref)" == "$before" ]] || fail "a refused run changed the run directory"
# With --force over a run of other stage names: no stale .chk or .pvd entries.
cp -r ref forced
touch forced/oldstage.chk
run run bed.toml --out forced --threads 1 --force
[[ ! -e forced/oldstage.chk && ! -e forced/rotate.chk && ! -e forced/particles.pvd ]] ||
  fail "--force left files of the old run: $(ls forced)"
[[ -f forced/settle.chk && -f forced/final.chk ]] || fail "--force run did not finish"
echo "ok   an existing run needs --force, which leaves nothing of the old run"

# 3. resume refuses another run's checkpoint and an edited scenario.toml.
cp -r ref other
cp bed/final.chk other/checkpoint.bin
expect_fail "belongs to another run" "$drumdem" resume other --quiet
cp -r ref edited
echo "# edited" >> edited/scenario.toml
expect_fail "scenario.toml was changed after the run started" "$drumdem" resume edited --quiet
expect_fail "not a drumdem run directory (no run.toml)" "$drumdem" resume bed/frames --quiet
echo "ok   resume refuses another run's checkpoint and an edited scenario"

# 4. Two processes on one directory: the second is refused, the first's files intact.
sed -e 's/^duration = 0.05/duration = 5.0/' from-bed.toml > long.toml
"$drumdem" run long.toml --out long --threads 1 --quiet &
pids+=($!)
for _ in $(seq 200); do [[ -f long/checkpoint.bin ]] && break; sleep 0.05; done
[[ -f long/checkpoint.bin ]] || fail "the long run wrote no checkpoint"
expect_fail "another drumdem process (pid ${pids[0]}) is writing this run directory" "$drumdem" resume long --quiet
expect_fail "another drumdem process" "$drumdem" run long.toml --out long --force --quiet
kill -9 "${pids[0]}"
wait "${pids[0]}" 2>/dev/null || true
if tr -d '\000' < long/monitors.csv | cmp -s - long/monitors.csv; then :; else fail "monitors.csv holds NUL bytes"; fi
echo "ok   a second process is refused"

# 5. Resume without the [initial] file and without trajectory.h5.
"$drumdem" run from-bed.toml --out moved --threads 1 --quiet &
pid=$!
pids+=("$pid")
# Five frames (0 to 0.01 s) mean the checkpoint of 0.005 s, which follows
# frames, is written: the resume then has frames to lose with trajectory.h5
# (the start checkpoint alone, under load, has none and warns of nothing).
until [[ -f moved/frames.csv ]] && (( $(wc -l < moved/frames.csv) >= 6 )); do
  kill -0 "$pid" 2>/dev/null || fail "the run ended before it could be killed"
  sleep 0.02
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
[[ ! -f moved/final.chk ]] || fail "the run finished before the kill"
mv bed.chk bed-moved.chk
rm moved/trajectory.h5
"$drumdem" resume moved --threads 1 --quiet 2> resume-err.txt || fail "resume without the [initial] file: $(cat resume-err.txt)"
grep -q "trajectory.h5" resume-err.txt || fail "no warning about the missing trajectory.h5"
same_checkpoint ref/final.chk moved/final.chk || fail "final.chk differs from the uninterrupted run"
cmp ref/monitors.csv moved/monitors.csv || fail "monitors.csv differs from the uninterrupted run"
last=$(tail -1 ref/frames.csv | cut -d, -f1)
need_h5py
first_h5=$("$py" -c "import h5py,sys; print(min(int(k) for k in h5py.File(sys.argv[1])['frames']))" moved/trajectory.h5)
(( first_h5 > 0 && first_h5 <= last )) || fail "trajectory.h5 renumbered its frames from $first_h5"
"$py" - "$work" <<'PY' || fail "frames of the recreated trajectory.h5 differ from the uninterrupted run's"
import h5py, numpy, sys
ref = h5py.File(sys.argv[1] + "/ref/trajectory.h5")["frames"]
got = h5py.File(sys.argv[1] + "/moved/trajectory.h5")["frames"]
for k in got:
    for d in ("position", "velocity", "angular_velocity"):
        assert numpy.array_equal(ref[k][d][()], got[k][d][()]), (k, d)
PY
echo "ok   resume without the [initial] file and trajectory.h5 (frames continue from $first_h5)"
echo "run directory: all cases passed"
