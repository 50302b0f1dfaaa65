#!/usr/bin/env bash
# Bad drum scenarios through the CLI: `drumdem run bad.toml` must exit with
# status 1 (not crash: no status >= 128, no 2 = internal error), print
# exactly one line on stderr, "drumdem: error: ...", naming the key (and
# FILE:LINE where the loader knows it), and write no run outputs.
#
# usage: bad_scenarios.sh PATH/TO/drumdem
set -euo pipefail
. "$(dirname "$0")/../support/cli_lib.sh"

drumdem=$(realpath "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/drumdem-bad.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
cases=0

# A good 2D drum scenario; each case edits a copy.
fixture good-drum-2d good.toml

# The good file runs (so each failure below is the edit's doing).
"$drumdem" run good.toml --out good-out --quiet --threads 1 || { echo "FAIL: good.toml does not run" >&2; exit 1; }
[[ -f good-out/final.chk ]] || { echo "FAIL: good.toml left no final.chk" >&2; exit 1; }

# Line of the first line of FILE matching the regex (for FILE:LINE checks).
line_of() { grep -n -m1 -E "$2" "$1" | cut -d: -f1; }

# expect_error NAME FILE FRAGMENT...: run FILE, check status, stderr, fragments.
expect_error() {
  local name=$1 file=$2
  shift 2
  cases=$((cases + 1))
  local status=0
  # VLIMIT (kB): a cap on virtual memory, so an allocation the check should avoid fails the case.
  ( if [[ -n "${VLIMIT:-}" && -z "${DRUMDEM_SANITIZED:-}" ]]; then ulimit -v "$VLIMIT"; fi
    exec "$drumdem" run "$file" --out "out-$name" --quiet --threads 1 ) > "$name.stdout" 2> "$name.stderr" || status=$?
  local err lines
  err=$(cat "$name.stderr")
  lines=$(wc -l < "$name.stderr")
  local bad=""
  (( status == 1 )) || bad+=" exit status $status (expected 1)"
  (( lines == 1 )) || bad+=" $lines lines on stderr (expected 1)"
  [[ "$err" == "drumdem: error: "* ]] || bad+=" stderr does not start with 'drumdem: error: '"
  local f
  for f in "$@"; do [[ "$err" == *"$f"* ]] || bad+=" missing '$f'"; done
  [[ ! -f "out-$name/final.chk" ]] || bad+=" a final.chk was written"
  if [[ -n "$bad" ]]; then
    echo "FAIL $name:$bad" >&2
    echo "  stderr: $err" >&2
    failures=$((failures + 1))
  else
    echo "ok   $name: $err"
  fi
}

# edit NAME SED-SCRIPT: good.toml with the edit, as NAME.toml.
edit() { sed -e "$2" good.toml > "$1.toml"; cmp -s good.toml "$1.toml" && { echo "FAIL: edit $1 changed nothing" >&2; exit 1; }; true; }

edit fill_fraction_above_1 's/^fill_fraction = 0.2/fill_fraction = 1.5/'
expect_error fill_fraction_above_1 fill_fraction_above_1.toml \
  "fill_fraction_above_1.toml:$(line_of fill_fraction_above_1.toml '^fill_fraction'): key 'fill.fill_fraction'" \
  "(0, 1]" "1.5"

# A full drum at the settled solid fraction 0.82: random placement jams near 0.55.
edit fill_does_not_fit 's/^fill_fraction = 0.2/fill_fraction = 1.0/'
expect_error fill_does_not_fit fill_does_not_fit.toml \
  "fill_does_not_fit.toml:$(line_of fill_does_not_fit.toml '^\[fill\]'): [fill]" "placed" "too small"

edit drum_unknown_key 's/^radius = 0.075/radius = 0.075\ncolour = "red"/'
expect_error drum_unknown_key drum_unknown_key.toml \
  "drum_unknown_key.toml:$(line_of drum_unknown_key.toml '^colour'): key 'drum.colour'" "not a known key"

edit stage_without_duration '/^duration = 0.002/d'
expect_error stage_without_duration stage_without_duration.toml \
  "key 'stage[0].duration'" "required" \
  "stage_without_duration.toml:$(line_of stage_without_duration.toml '^\[\[stage\]\]')"

edit schedule_decreasing 's/^drum_speed = 0.0/drum_speed_schedule = [[0.0, 0.0], [0.5, 1.0], [0.2, 2.0]]/'
expect_error schedule_decreasing schedule_decreasing.toml \
  "schedule_decreasing.toml:$(line_of schedule_decreasing.toml '^drum_speed_schedule'): key 'stage[0].drum_speed_schedule'" \
  "must not decrease"

edit drum_schedule_decreasing 's/^centre = \[0.0, 0.0\]/centre = [0.0, 0.0]\nspeed_schedule = [[1.0, 0.0], [0.5, 1.0]]/'
expect_error drum_schedule_decreasing drum_schedule_decreasing.toml \
  "drum_schedule_decreasing.toml:$(line_of drum_schedule_decreasing.toml '^speed_schedule'): key 'drum.speed_schedule'" \
  "must not decrease"

# The drum's material: missing, undefined, or with no [[contact]] for the particles.
edit drum_material_missing '/^\[drum\]/,/^\[fill\]/{/^material/d}'
expect_error drum_material_missing drum_material_missing.toml "key 'drum.material'" "required" \
  "drum_material_missing.toml:$(line_of drum_material_missing.toml '^\[drum\]')"

edit drum_material_undefined '/^\[drum\]/,/^\[fill\]/{s/^material = "glass"/material = "steel"/}'
expect_error drum_material_undefined drum_material_undefined.toml \
  "drum_material_undefined.toml:$(line_of drum_material_undefined.toml '^material = "steel"'): key 'drum.material'" \
  "'steel'" "no [[material]] defines"

edit drum_material_no_contact '/^\[drum\]/,/^\[fill\]/{s/^material = "glass"/material = "steel"/}; s/^\[\[contact\]\]/[[material]]\nname = "steel"\nyoungs_modulus = 200.0e9\npoisson_ratio = 0.29\ndensity = 7850.0\n\n[[contact]]/'
expect_error drum_material_no_contact drum_material_no_contact.toml \
  "drum_material_no_contact.toml" "no [[contact]] for materials" "'glass', 'steel'" "drum"

edit step_above_critical 's/^time_step_fraction = 0.2/time_step = 1.0e-3/'
expect_error step_above_critical step_above_critical.toml \
  "step_above_critical.toml:$(line_of step_above_critical.toml '^time_step ='): key 'simulation.time_step'" \
  "above the critical time step" "allow_supercritical_time_step"

edit incline_in_2d 's/^radius = 0.075/radius = 0.075\nincline = 5.0/'
expect_error incline_in_2d incline_in_2d.toml \
  "incline_in_2d.toml:$(line_of incline_in_2d.toml '^incline'): key 'drum.incline'" "3D drums only"

# A particle straddling the wall (centre 74 mm from the axis, radius 2 mm,
# drum radius 75 mm) after one that fits; no fill.
sed -e '/^\[fill\]/,/^seed/d' good.toml > particle_outside.toml
printf '\n[[particle]]\nposition = [0.0, -0.07, 0.0]\nradius = 0.002\nmaterial = "glass"\n' >> particle_outside.toml
printf '\n[[particle]]\nposition = [0.074, 0.0, 0.0]\nradius = 0.002\nmaterial = "glass"\n' >> particle_outside.toml
expect_error particle_outside particle_outside.toml \
  "particle_outside.toml:$(($(line_of particle_outside.toml '^position = \[0.074') - 1)): particle 1 at (0.074, 0, 0) m does not lie inside the [drum]" \
  "radius 0.075 m"

edit region_unknown 's/^region = "drum"/region = "sphere"/'
expect_error region_unknown region_unknown.toml \
  "region_unknown.toml:$(line_of region_unknown.toml '^region'): key 'fill.region'" "'sphere' is not known"

edit drum_radius_negative 's/^radius = 0.075/radius = -0.075/'
expect_error drum_radius_negative drum_radius_negative.toml \
  "drum_radius_negative.toml:$(line_of drum_radius_negative.toml '^radius'): key 'drum.radius'" "must be > 0" "-0.075"

# Escape during the run (thesis B.2.1): a disc thrown at the wall with a step
# 15 times the critical one leaves the drum in its first step; the run stops.
sed -e 's/^time_step_fraction = 0.2/time_step = 1.0e-3\nallow_supercritical_time_step = true/' \
    -e '/^\[fill\]/,/^seed/d' good.toml > escape.toml
printf '\n[[particle]]\nposition = [0.07, 0.0, 0.0]\nvelocity = [10.0, 0.0, 0.0]\nradius = 0.002\nmaterial = "glass"\n' >> escape.toml
expect_error escape escape.toml "particle 0 escaped the drum" "at (0.08, -9.81e-06, 0) m" "at step 1 "

# Accepted nonsense (each ran before, or crashed): counts, schedules, steps.
edit count_inf 's/^fractions = \[\[0.004, 1.0\]\]/sizes = [[0.004, inf]]/; /^fill_fraction/d'
expect_error count_inf count_inf.toml "key 'fill.sizes'" "finite numbers"
edit count_huge 's/^fractions = \[\[0.004, 1.0\]\]/sizes = [[0.004, 1e20]]/; /^fill_fraction/d'
expect_error count_huge count_huge.toml "key 'fill.sizes'" "whole numbers up to"
# A billion particles of 4 mm in a 75 mm drum: refused at once, nothing allocated.
edit count_billion 's/^fractions = \[\[0.004, 1.0\]\]/sizes = [[0.004, 1000000000]]/; /^fill_fraction/d'
VLIMIT=2000000 expect_error count_billion count_billion.toml "key 'fill.sizes'" "cannot fit"
edit count_fractions_huge 's/^fill_fraction = 0.2/count = 2000000000/'
expect_error count_fractions_huge count_fractions_huge.toml "key 'fill.count'" "must lie in [1, "
edit schedule_nan 's/^drum_speed = 0.0/drum_speed_schedule = [[0.0, 0.0], [0.001, nan]]/'
expect_error schedule_nan schedule_nan.toml "key 'stage[0].drum_speed_schedule'" "finite numbers"
edit schedule_inf 's/^drum_speed = 0.0/drum_speed_schedule = [[0.0, inf]]/'
expect_error schedule_inf schedule_inf.toml "key 'stage[0].drum_speed_schedule'" "finite numbers"
edit drum_speed_nan 's/^drum_speed = 0.0/drum_speed = nan/'
expect_error drum_speed_nan drum_speed_nan.toml "key 'stage[0].drum_speed'" "finite"
edit duration_huge 's/^duration = 0.002/duration = 1e300/'
expect_error duration_huge duration_huge.toml "key 'stage[0].duration'" "time steps" "at most"
edit step_tiny 's/^time_step_fraction = 0.2/time_step = 1e-300/'
expect_error step_tiny step_tiny.toml "key 'stage[0].duration'" "at most"
edit interval_tiny 's/^\[\[stage\]\]/[output]\nframe_interval = 2.66e-9\n\n[[stage]]/'
expect_error interval_tiny interval_tiny.toml "key 'output.frame_interval'" "at least one time step"
edit interval_huge 's/^\[\[stage\]\]/[output]\nmonitor_interval = 1e300\n\n[[stage]]/'
expect_error interval_huge interval_huge.toml "key 'output.monitor_interval'" "at most"

# Stage names become file names.
for bad in '../escape' 'a/b' '' '.hidden' 'final'; do
  tag=$(echo "stage_name_${bad}" | tr -c 'a-z_\n' 'x')
  edit "$tag" "s|^name = \"settle\"|name = \"$bad\"|"
  expect_error "$tag" "$tag.toml" "$tag.toml:$(( $(line_of "$tag.toml" '^duration = 0.002') - 1 )): key 'stage[0].name'"
  [[ ! -e escape.chk && ! -e ../escape.chk ]] || { echo "FAIL: a checkpoint escaped the run directory" >&2; failures=$((failures + 1)); }
done
sed -e 's/^name = "settle"/name = "same"/' good.toml > stage_name_twice.toml
printf '\n[[stage]]\nname = "same"\nduration = 0.001\n' >> stage_name_twice.toml
expect_error stage_name_twice stage_name_twice.toml "key 'stage[1].name'" "earlier stage"

# Overlapping particles at the start: 20,000 at one point are refused in one
# line, without a pair list (it held 2e8 pairs: std::bad_alloc).
sed -e '/^\[fill\]/,/^seed/d' good.toml > coincident.toml
for _ in $(seq 20000); do printf '[[particle]]\nposition = [0.0, 0.0, 0.0]\nradius = 0.002\nmaterial = "glass"\n'; done >> coincident.toml
VLIMIT=2000000 expect_error coincident coincident.toml "[[particle]] 0 overlaps [[particle]] 1"

# A spray over particles whose contact is not JKR: a bond's energy would pull nothing.
cp good.toml spray_not_jkr.toml
printf '\n[[spray]]\nsource = [0.0, 0.03, 0.0]\ncone_angle = 80.0\nheight = 0.02\nmax_energy = 1.0\ndry_out_factor = 5.0\nmax_dry_time = 0.157\n' >> spray_not_jkr.toml
expect_error spray_not_jkr spray_not_jkr.toml "spray_not_jkr.toml:$(line_of spray_not_jkr.toml '^normal = "hertz"'): key 'contact[0].normal'" \
  'set normal = "jkr"' "[[spray]] at line $(line_of spray_not_jkr.toml '^\[\[spray\]\]')"

# Not a scenario file.
mkdir -p a_directory
expect_error scenario_directory a_directory "a_directory: is a directory, not a scenario file"
expect_error scenario_device /dev/zero "/dev/zero: is not a regular file"
expect_error scenario_missing no-such.toml "no-such.toml: cannot open scenario file"

# A checkpoint of the other dimension.
sed -e 's/^dimension = 2/dimension = 3/' -e 's/^centre = \[0.0, 0.0\]/centre = [0.0, 0.0]\nlength = 0.01/' \
    -e '/^\[fill\]/,/^seed/c [initial]\ncheckpoint = "good-out/final.chk"' good.toml > checkpoint_2d_in_3d.toml
expect_error checkpoint_2d_in_3d checkpoint_2d_in_3d.toml "key 'initial.checkpoint'" "holds a 2D state; this scenario is 3D"

# --threads: 0, negative and absurd counts are refused.
for n in 0 -1 2147483647; do
  cases=$((cases + 1))
  status=0
  "$drumdem" run good.toml --out "threads$n" --quiet --threads "$n" 2> "threads$n.stderr" || status=$?
  if (( status == 1 )) && grep -q -- "--threads must lie in \[1, 1024\] (got $n)" "threads$n.stderr" && [[ ! -e "threads$n" ]]; then
    echo "ok   threads $n: $(cat "threads$n.stderr")"
  else
    echo "FAIL threads $n: status $status: $(cat "threads$n.stderr")" >&2
    failures=$((failures + 1))
  fi
done

# More threads than cores runs, with a warning that says why it is slow.
cases=$((cases + 1))
cores=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)  # nproc obeys OMP_NUM_THREADS, OpenMP's core count does not
over=$(( cores + 1 ))
if OMP_WAIT_POLICY=passive "$drumdem" run good.toml --out oversubscribed --quiet --threads "$over" 2> over.stderr &&
   grep -q "warning: $over threads on $cores cores" over.stderr && [[ -f oversubscribed/final.chk ]]; then
  echo "ok   threads $over: $(cat over.stderr)"
else
  echo "FAIL threads $over: $(cat over.stderr)" >&2
  failures=$((failures + 1))
fi

echo "$cases cases, $failures failed"
(( failures == 0 ))
