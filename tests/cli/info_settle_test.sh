#!/usr/bin/env bash
# `drumdem info` as the README tells a user to take it: without a settled
# bed it times the loose fill, and calls the estimate a lower bound if the
# fill still holds few contacts after the probe (rolling-2d's 5000 discs,
# a millisecond of their fall) but not once it has landed (the small
# drum's 240 discs land within the probe's 0.18 s); `--settle` settles the
# scenario's bed once (its own settle stage) and times the turning bed; a
# later `info` finds that bed in the cache. The estimate is the steps times
# the particles over the measured rate.
#
# usage: info_settle_test.sh PATH/TO/drumdem PROJECT_SOURCE_DIR
set -euo pipefail
. "$(dirname "$0")/../support/cli_lib.sh"

drumdem=$(realpath "$1")
source_dir=$(realpath "$2")
work=$(mktemp -d "${TMPDIR:-/tmp}/drumdem-info.XXXXXX")
trap 'rm -rf "$work"' EXIT
export DRUMDEM_SCENE_CACHE="$work/cache"
fixture small-drum-2d "$work/small-drum.toml"

# check JSON_FILE SETTLED LOWER_BOUND BASIS_WORDS: the JSON's flags, that
# its basis names the bed and says "lower bound" exactly when the flag does,
# and the arithmetic of the estimate.
check() {
  python3 - "$@" <<'PY' || fail "info --json: $(cat "$1")"
import json, sys
d = json.load(open(sys.argv[1]))
settled, lower, words = sys.argv[2] == "true", sys.argv[3] == "true", sys.argv[4]
assert d["estimate_on_settled_bed"] == settled, d["estimate_on_settled_bed"]
assert d["expected_run_time_is_lower_bound"] == lower, d["expected_run_time_is_lower_bound"]
assert words in d["estimate_basis"], d["estimate_basis"]
assert ("lower bound" in d["estimate_basis"]) == lower, d["estimate_basis"]
assert d["trial_error"] == "", d["trial_error"]
rate = d["measured_particle_steps_per_second"]
assert rate > 0, rate
assert abs(d["expected_run_time_s"] - d["steps"] * d["particles"] / rate) <= 1e-9 * d["expected_run_time_s"]
# A lower bound: the bed timed held under one contact a particle.
assert (d["trial_contacts_per_particle"] < 1.0) == lower, d["trial_contacts_per_particle"]
PY
}

"$drumdem" info --json --threads 1 "$source_dir/scenarios/rolling-2d.toml" > "$work/falling.json"
check "$work/falling.json" false true "loose fill"

"$drumdem" info --json --threads 1 "$work/small-drum.toml" > "$work/loose.json"
check "$work/loose.json" false false "loose fill"
[[ ! -d "$work/cache" ]] || [[ -z "$(ls -A "$work/cache")" ]] || fail "info without --settle wrote the cache"

"$drumdem" info --settle --json --threads 1 "$work/small-drum.toml" > "$work/settled.json"
check "$work/settled.json" true false "settled now"

"$drumdem" info --json --threads 1 "$work/small-drum.toml" > "$work/cached.json"
check "$work/cached.json" true false "cached"

# The text form names the same basis.
"$drumdem" info --threads 1 "$work/small-drum.toml" | grep -q "cached" || fail "info's text does not name the cached bed"
echo "info --settle: loose fill, settled now, cached: ok"
