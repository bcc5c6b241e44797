#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Drag-modulation aerocapture (docs/guidance/drag-modulation.md) through the real CLI: the Venus
# SmallSat-class and Titan scenarios leave captured with the apoapsis error within about twice
# the measured one (Venus +1.33 %, Titan +0.51 %), the skirt jettison's bookkeeping in
# summary.json (mass, reference area and C_D after it, the final mass and C_D), the dm_* columns
# (both in process against their goldens and digests, Venus also over DDS: integration_scenarios_*); and the
# Venus guided capture range (edl corridor
# --guided) equal to the theoretical corridor (skirt kept on the shallow side, jettisoned at
# entry on the steep side) to the bisection tolerance.
# usage: test_drag_modulation.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d /tmp/edl-test-dragmod.XXXXXX)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"

# body  |apoapsis error| bound (%)  mass before, drop, area after, C_D after
set -- venus 2.5 68.2 5 0.42133 1.0 titan 1.0 100 10 0.4 1.0
while [ $# -ge 6 ]; do
  name=${1}_drag_modulation; shift
  "$edl" run "$src/scenarios/$name.yaml" --transport inproc --out "$work/$name" --quiet \
    >"$work/$name.log" 2>&1
  check "$name exit" $? "$(tail -2 "$work/$name.log")"
  for col in dm_phase dm_pred_apo_kept_alt_m dm_pred_apo_jett_alt_m dm_jettison_time_s \
    dm_jettisoned_at_s dm_density_factor dm_iterations dm_pred_steps; do
    head -1 "$work/$name/fsw.csv" | tr ',' '\n' | grep -qx "$col"
    check "$name column $col" $? "not in fsw.csv"
  done
  /usr/bin/python3 - "$work/$name" "$@" <<'PY'
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
bound, m0, drop, area, cd = (float(x) for x in sys.argv[2:7])
a = s["aerocapture"]
ev = [e for e in s["events"] if e["name"] == "skirt_jettison"]
rows = list(csv.DictReader(open(sys.argv[1] + "/fsw.csv")))
phases = sorted({int(r["dm_phase"]) for r in rows})
at = float(rows[-1]["dm_jettisoned_at_s"])
print("  %s: %s, apoapsis error %.2f %%, dV %.1f m/s, jettison at %.2f s (guidance %.2f s)"
      % (s["scenario"], a["outcome"], a["apoapsis_error_pct"], a["dv_total_mps"],
         ev[0]["time_s"] if ev else -1, at))
assert s["stop_reason"] == "exit_altitude_m"
assert a["outcome"] == "captured"
assert abs(a["apoapsis_error_pct"]) <= bound, "apoapsis error above bound"
assert len(ev) == 1, "one jettison"
e = ev[0]
assert abs(e["mass_after_kg"] - (m0 - drop)) < 1e-9, e
assert e["ref_area_after_m2"] == area and e["cd_after"] == cd, e
assert abs(s["final"]["mass_kg"] - (m0 - drop)) < 1e-9 and s["jettisoned_kg"] == drop
assert s["final"]["cd"] == cd
# the plant's event is the frame after the guidance's jettison (the bit goes out with it)
assert 0.0 <= e["time_s"] - at <= 0.021, (e["time_s"], at)
assert phases == [0, 1, 2, 3], phases
assert max(int(r["dm_iterations"]) for r in rows) <= 6
PY
  check "$name aerocapture" $? "see above"
  shift 5
done

# the guided capture range equals the theoretical corridor (tolerance 0.005 deg)
"$edl" corridor "$src/scenarios/venus_drag_modulation.yaml" --tol-deg 0.005 \
  --steep-set vehicle.mass_kg=63.2 --steep-set vehicle.ref_area_m2=0.42133 \
  --steep-set 'vehicle.aero={model: constant, cd: 1.0, cl: 0}' --json "$work/theory.json" \
  >"$work/theory.log" 2>&1
check "theoretical corridor" $? "$(cat "$work/theory.log")"
"$edl" corridor "$src/scenarios/venus_drag_modulation.yaml" --tol-deg 0.005 --guided 3 \
  --json "$work/guided.json" >"$work/guided.log" 2>&1
check "guided corridor" $? "$(cat "$work/guided.log")"
/usr/bin/python3 - "$work" <<'PY'
import json, sys
t = json.load(open(sys.argv[1] + "/theory.json"))
g = json.load(open(sys.argv[1] + "/guided.json"))
print("  theoretical %.4f .. %.4f deg (width %.4f), guided %.4f .. %.4f deg (width %.4f)"
      % (t["steep"]["fpa_deg"], t["shallow"]["fpa_deg"], t["width_deg"],
         g["steep"]["fpa_deg"], g["shallow"]["fpa_deg"], g["width_deg"]))
assert g["guided"] is True and t["guided"] is False
for side in ("steep", "shallow"):
    assert abs(t[side]["fpa_deg"] - g[side]["fpa_deg"]) <= 0.0101, side
assert 0.4 <= t["width_deg"] <= 0.5, "the published requirement: at least 0.4 deg"
PY
check "corridor guided == theoretical" $? "see above"
finish
