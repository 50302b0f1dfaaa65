#!/usr/bin/env bash
# Writes the seed corpora of the checkpoint and run_directory fuzz targets
# (docs/reliability.md) from small runs of this build, so that the seeds are
# of the current checkpoint, frame and monitor formats: a seed of an older
# format is refused at its version line and fuzzes nothing behind it.
# tests/cli/fuzz_seeds_test.sh fails when the committed seeds are stale;
# rerun this then and commit fuzz/corpus.
#
# usage: fuzz/make_seeds.sh DRUMDEM [OUT_DIR]   (default OUT_DIR: fuzz/corpus)
set -euo pipefail
drumdem=$(realpath "$1")
out=$(realpath -m "${2:-$(dirname "$0")/corpus}")
work=$(mktemp -d)
trap '[[ -n ${KEEP:-} ]] || rm -rf "$work"' EXIT
mkdir -p "$out/checkpoint" "$out/run_directory"

# The drum scenario of checkpoint_target.cpp (materials, laws, drum), so a
# seed is adopted by the target and steps; DIMENSION, LAWS and EXTRA vary.
drum_scenario() {  # dimension glass-glass-law-lines extra-tables
  local length=""
  [[ $1 == 3 ]] && length=$'length = 0.02\nends = "periodic"'
  cat <<EOF
[simulation]
dimension = $1
duration = 1.0

[[material]]
name = "glass"
youngs_modulus = 70.0e6
poisson_ratio = 0.3
density = 2650.0

[[material]]
name = "steel"
youngs_modulus = 200.0e6
poisson_ratio = 0.29
density = 7800.0

[[contact]]
materials = ["glass", "glass"]
$2

[[contact]]
materials = ["glass", "steel"]
normal = "hertz"
friction = 0.3
damping_ratio = 0.1

[[contact]]
materials = ["steel", "steel"]
normal = "hertz"
friction = 0.3
damping_ratio = 0.1

[drum]
radius = 0.05
centre = [0.0, 0.0]
material = "steel"
$length
speed = 2.0

[output]
monitor_interval = 0.05

$3
EOF
}

fill() {  # diameter fill_fraction
  printf '[fill]\nregion = "drum"\nfractions = [[%s, 1.0]]\nfill_fraction = %s\nmaterial = "glass"\nseed = 1\n' "$1" "$2"
}

hertz=$'normal = "hertz"\nfriction = 0.3\ndamping_ratio = 0.1'
rolling=$'normal = "hertz"\nfriction = 0.3\ndamping_ratio = 0.1\nrolling = "epsd"\nrolling_friction = 0.1\nrolling_stiffness = 2.25\nrolling_damping = 0.3'
jkr=$'normal = "jkr"\nsurface_energy = 0.0\ntangential = "thornton_adhesive"\nfriction = 0.3\ndamping_ratio = 0.1'
spray=$'[[spray]]\nsource = [0.0, 0.0, 0.01]\naxis = [0.0, -1.0, 0.0]\ncone_angle = 90.0\nheight = 0.05\nmax_energy = 1.0\ndry_out_factor = 5.0\nmax_dry_time = 0.157\nwetting_time = 0.001'

# name dimension laws extra steps: the checkpoint after STEPS steps (contacts
# with history, the drum turned), the bed settling onto the wall.
checkpoint_seed() {
  drum_scenario "$2" "$3" "$4" > "$work/$1.toml"
  "$drumdem" run "$work/$1.toml" --out "$work/$1" --threads 1 --quiet --max-steps "$5" > /dev/null
  cp "$work/$1/checkpoint.bin" "$out/checkpoint/$1.chk"
}
checkpoint_seed drum-2d-few 2 "$hertz" "$(fill 0.02 0.05)" 20000
checkpoint_seed drum-2d 2 "$hertz" "$(fill 0.008 0.2)" 20000
checkpoint_seed drum-3d 3 "$hertz" "$(fill 0.008 0.05)" 20000
checkpoint_seed drum-3d-rolling 3 "$rolling" "$(fill 0.008 0.05)" 20000
checkpoint_seed drum-3d-wet 3 "$jkr" "$(fill 0.008 0.05)"$'\n'"$spray" 20000

# The run of run_directory_target.cpp: its files, and variants of them.
rd="$work/rd"
cat > "$work/rd.toml" <<'EOF'
[simulation]
dimension = 2
duration = 0.0004
[[material]]
name = "glass"
youngs_modulus = 70.0e6
poisson_ratio = 0.3
density = 2650.0
[[contact]]
materials = ["glass", "glass"]
normal = "hertz"
friction = 0.3
damping_ratio = 0.1
[drum]
radius = 0.03
centre = [0.0, 0.0]
material = "glass"
speed = 2.0
[fill]
region = "drum"
fractions = [[0.003, 1.0]]
fill_fraction = 0.1
material = "glass"
seed = 1
[output]
frame_interval = 0.0002
monitor_interval = 0.0001
EOF
"$drumdem" run "$work/rd.toml" --out "$rd" --threads 1 --quiet > /dev/null
id=$(sed -n "s/^run_id = '\(.*\)'$/\1/p" "$rd/run.toml")
identity=$(sed "s/$id/@RUN_ID@/" "$rd/run.toml")
{ echo "$identity"; echo "===="; cat "$rd/frames.csv"; echo "===="; cat "$rd/monitors.csv"; } > "$out/run_directory/full.txt"
{ echo "$identity"; echo "===="; head -n 2 "$rd/frames.csv"; echo "===="; head -n 3 "$rd/monitors.csv"; } > "$out/run_directory/cut-short.txt"
echo "$identity" > "$out/run_directory/identity-only.txt"
{ echo "$identity"; echo "===="; cat "$rd/frames.csv"; } > "$out/run_directory/no-monitors.txt"
{ sed "s/$id/a52e415c2bef4f01b02b6bc2aa7fabc4/" "$rd/run.toml"; echo "===="; cat "$rd/frames.csv"; echo "===="; cat "$rd/monitors.csv"; } > "$out/run_directory/other-run.txt"
echo "seeds written to $out/checkpoint and $out/run_directory"
