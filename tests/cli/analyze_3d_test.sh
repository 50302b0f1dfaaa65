#!/usr/bin/env bash
# `drumdem analyze` of a 3D run end to end: a small inclined slice with
# periodic ends (tests/support/scenarios/small-inclined-slice-3d.toml, the
# shape of the thesis's cascading slice) analysed into its tables,
# summary.json and report, with numbers a turning bed of spheres must have:
# a toe and an angle of repose where a bed puts them, the wall carrying the
# bed, no particle in flight, a dense but possible solid fraction, and the
# incline's axial drift faster in the cascade than in the bed, of the order
# of Saeman's prediction (eq 6.8), followed across the periodic ends.
#
# usage: analyze_3d_test.sh PATH/TO/drumdem SOURCE_DIR
set -euo pipefail
. "$(dirname "$0")/../support/cli_lib.sh"
drumdem=$(realpath "$1")
src=$(realpath "$2")
need_h5py
work=$(mktemp -d "${TMPDIR:-/tmp}/drumdem-analyze-3d.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

"$drumdem" run "$src/tests/support/scenarios/small-inclined-slice-3d.toml" --out run --threads 1 --quiet
"$drumdem" analyze run > analyze.out || fail "analyze exited $?: $(cat analyze.out)"
[ -s run/analysis/report.html ] || fail "no report.html"
images=$(grep -o '<img ' run/analysis/report.html | wc -l)
[ "$images" -ge 8 ] || fail "report.html has $images images"

PYTHONPATH="$src/python" "$py" - <<'PY' || fail "the 3D slice's numbers"
import math
import numpy as np
import drumdem

run = drumdem.open_run("run")
s = run.analysis.summary
def check(what, value, lo, hi):
    assert value is not None and lo <= value <= hi, f"{what} = {value}, not in [{lo}, {hi}]"

assert s["model"]["dimension"] == 3 and s["model"]["particles"] == 420, s["model"]
check("tilt (deg)", s["model"]["tilt_deg"], 5 - 1e-9, 5 + 1e-9)
assert s["window"]["frames"] == 151, s["window"]
# Froude number 0.033, wall friction 0.75: the bed turns with the wall and
# flows down its surface; nothing slips, flies or rides round.
assert s["regime"] in ("rolling", "cascading"), (s["regime"], s["regime_rule"])
e = s["regime_evidence"]
check("airborne fraction", e["airborne_fraction"], 0, 0.005)
check("wall layer's speed / drum's", e["wall_slip_ratio"], 0.6, 1.05)
check("mid-arc slip", s["wall"]["mid_arc_slip"], -0.05, 0.3)
# Toe and repose where a rolling bed of glass-like spheres has them.
check("toe contact angle (deg)", s["toe_contact_angle_deg"], 30, 60)
check("dynamic angle of repose (deg)", s["dynamic_angle_of_repose_deg"], 18, 40)
check("static angle of repose (deg)", s["static_angle_of_repose_deg"], s["dynamic_angle_of_repose_deg"], 50)
check("coordination", s["toe_shoulder"]["mean_coordination"], 2.5, 6)
check("filling angle (deg)", s["regime_numbers"]["filling_angle_deg"], 55, 90)
x = s["cross_section"]
check("Parker interface r (m)", x["parker_interface_r_m"], x["surface_r_m"], 0.02)
check("active/passive ratio", s["active_passive_ratio"], 0.1, 2.0)
# Spheres' volume over the cells' volume (the cell times the slice's length):
# dense, but below the densest packing of spheres.
f = run.analysis.table("field")
full = f["samples"] > 0
check("largest solid fraction", float(np.nanmax(f["solid_fraction"][full])), 0.45, math.pi / (3 * math.sqrt(2)))
# The incline drives the bed along +z, the cascade faster than the bed.
t = s["tracers"]
assert 0 < t["bed_axial_velocity_m_s"] < t["cascade_axial_velocity_m_s"], t
check("cascade / Saeman axial velocity", t["cascade_axial_velocity_m_s"] / t["saeman_axial_velocity_m_s"], 1 / 3, 3)
check("circulation period (s)", s["circulation_period_s"], 0.1, s["window"]["to_s"] - s["window"]["from_s"])
# Positions stay in the periodic box, but for the drift the list allows
# before its next build (half the skin, 0.2 r_min, at either end); the
# tracers' z is unrolled across it.
z = np.concatenate([fr.position[:, 2] for fr in run.frames[-5:]])
check("z range (m)", float(z.max() - z.min()), 0, 0.008 + 0.2 * 0.001)
tr = run.analysis.table("tracers")
travel = max(np.ptp(tr["z_unrolled_m"][tr["id"] == i]) for i in np.unique(tr["id"]))
check("longest tracer travel along z (m)", float(travel), 0.008, 0.1)
PY
echo "analyze 3D slice: all checks passed"
