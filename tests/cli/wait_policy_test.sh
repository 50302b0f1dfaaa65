#!/usr/bin/env bash
# drumdem's OpenMP threads spin briefly, then sleep (src/cli/wait_policy.cpp):
# libgomp must read the shorter spin count drumdem sets, and a user's own
# OMP_WAIT_POLICY or GOMP_SPINCOUNT must win. libgomp prints what it read
# with OMP_DISPLAY_ENV=verbose.
set -euo pipefail
. "$(dirname "$0")/../support/cli_lib.sh"
drumdem=$1
scenario="$support_dir/../../scenarios/hertz-impact.toml"
spin() {  # the GOMP_SPINCOUNT libgomp read, running drumdem with the environment "$@"
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "$@" OMP_DISPLAY_ENV=verbose "$drumdem" info "$scenario" 2>&1 >/dev/null |
    sed -n "s/^ *GOMP_SPINCOUNT = '\([0-9]*\)'.*/\1/p"
}
[[ "$(spin)" == 10000 ]] || fail "drumdem's default spin count not read by libgomp: GOMP_SPINCOUNT = '$(spin)', expected 10000"
[[ "$(spin GOMP_SPINCOUNT=123)" == 123 ]] || fail "a user's GOMP_SPINCOUNT=123 was not kept: '$(spin GOMP_SPINCOUNT=123)'"
[[ "$(spin OMP_WAIT_POLICY=passive)" == 0 ]] || fail "a user's OMP_WAIT_POLICY=passive was not kept"
[[ "$(spin OMP_WAIT_POLICY=active)" != 10000 ]] || fail "a user's OMP_WAIT_POLICY=active was overridden"
echo "wait policy: ok"
