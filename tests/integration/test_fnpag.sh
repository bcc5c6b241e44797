#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# FNPAG aerocapture (docs/guidance/fnpag.md) through the real CLI: the Venus FNPAG scenario
# leaves the atmosphere captured, with summary.json's aerocapture block and the fn_* columns in
# fsw.csv, the apoapsis error within 0.1 % (measured -0.04 %) and the correction dV within
# 1.2 m/s of the measured 66.8 m/s (Titan's and Neptune's nominal cases are pinned by their
# goldens in integration_scenarios_inproc_*, Venus's also over DDS in integration_scenarios_dds);
# the reduced
# closed-loop sweep across the Venus corridor (scripts/hypas_sweep.py: entry -6.4, -6.1, -5.8 deg
# in the mean, 3-sigma-low and 3-sigma-high atmospheres; the full sweep and its corridor ends are
# in docs/guidance/fnpag.md#corridor-sweep): all 9 captured within the 90 m/s budget and within
# 5 % of the target apoapsis, the errors within -0.5 % .. +3 % (measured -0.23 % .. +1.54 %, the
# largest low3 at -6.4 deg; +3.16 % before the final-phase reserve); and the first 10 held-out
# Venus trials of scenarios/campaigns/hypas_heldout.yaml (cases FNPAG was not tuned on,
# docs/guidance/fnpag.md#held-out-robustness) flown with FNPAG, whose counts are exact (runs are
# reproducible by index): no fewer captured, within the 90 m/s budget and within 5 % of the
# target apoapsis than measured when the docs were made.
# usage: test_fnpag.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d /tmp/edl-test-fnpag.XXXXXX)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"

# body  |apoapsis error| bound (%)  dV bound (m/s)
set -- venus 0.1 68
while [ $# -ge 3 ]; do
  name=${1}_fnpag_aerocapture; apo=$2; dv=$3; shift 3
  "$edl" run "$src/scenarios/$name.yaml" --transport inproc --out "$work/$name" --quiet \
    >"$work/$name.log" 2>&1
  check "$name exit" $? "$(tail -2 "$work/$name.log")"
  for col in fn_phase fn_bnkcmd_deg fn_switch_energy_jpkg fn_switch_time_s fn_bank_final_deg \
    fn_pred_apo_alt_m fn_pred_err fn_density_factor fn_iterations fn_pred_steps fn_wedge_deg \
    fn_bnk_sum; do
    head -1 "$work/$name/fsw.csv" | tr ',' '\n' | grep -qx "$col"
    check "$name column $col" $? "not in fsw.csv"
  done
  /usr/bin/python3 - "$work/$name" "$apo" "$dv" <<'PY'
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
a = s["aerocapture"]
rows = list(csv.DictReader(open(sys.argv[1] + "/fsw.csv")))
phases = sorted({int(r["fn_phase"]) for r in rows})
it = max(int(r["fn_iterations"]) for r in rows)
# iter_max (8) predictions a call; the cycle of the switch runs both correctors (16)
over = sum(1 for r in rows if int(r["fn_iterations"]) > 8)
print("  %s: %s, apoapsis error %.2f %%, dV %.1f m/s, phases %s, at most %d predictions a call"
      % (s["scenario"], a["outcome"], a["apoapsis_error_pct"], a["dv_total_mps"], phases, it))
assert s["stop_reason"] == "exit_altitude_m"
assert a["outcome"] == "captured"
assert abs(a["apoapsis_error_pct"]) <= float(sys.argv[2]), "apoapsis error above bound"
assert a["dv_total_mps"] <= float(sys.argv[3]), "dV above bound"
assert phases == [0, 1, 2, 3], "not every phase flown"
assert it <= 16 and over <= 1, "more predictions per call than the correctors' bounds"
PY
  check "$name aerocapture" $? "see above"
done

out=$(/usr/bin/python3 "$src/scripts/hypas_sweep.py" "$src/scenarios/venus_fnpag_aerocapture.yaml" \
  --edl "$edl" --fpa-deg=-6.4,-6.1,-5.8 --atmos mean,low3,high3 --jobs 2)
echo "$out"
[ "$(echo "$out" | awk '$5 == "captured"' | wc -l)" -eq 9 ]
check "sweep: 9 captured rows" $? "$(echo "$out" | tail -4)"
echo "$out" | grep -q '^captured 100.00 %, within 90 m/s dV 100.00 %'
check "sweep: all captured within 90 m/s" $? "$(echo "$out" | tail -4)"
echo "$out" | grep -q '^within 5 % of the target apoapsis 100.00 %'
check "sweep: all within 5 % of the target apoapsis" $? "$(echo "$out" | tail -4)"
echo "$out" | awk '/^apoapsis error %:/ { e = 1; ok = ($5 + 0 >= -0.5) && ($NF + 0 <= 3.0) }
  END { exit !(e && ok) }'
check "sweep: apoapsis errors within -0.5 % .. +3 % (measured -0.23 .. +1.54 %)" $? \
  "$(echo "$out" | tail -1)"

"$edl" mc "$src/scenarios/venus_fnpag_aerocapture.yaml" \
  --dispersions "$src/scenarios/campaigns/hypas_heldout.yaml" --trials 10 --jobs 2 \
  --out "$work/heldout" --quiet --no-report >/dev/null
check "held-out edl mc" $? "exit status"
/usr/bin/python3 - "$work/heldout" <<'PY'
import csv, json, sys
c = json.load(open(sys.argv[1] + "/campaign.json"))
rows = list(csv.DictReader(open(sys.argv[1] + "/trials.csv")))
ac = c["aerocapture"]
near = sum(1 for r in rows if abs(float(r["aerocapture.apoapsis_error_pct"])) < 5.0)
print("  held-out Venus FNPAG, 10 trials: captured %d, within 90 m/s %d, within 5 %% apoapsis %d"
      % (ac["captured"], ac["within_budget"], near))
sys.exit(0 if ac["trials"] == 10 and ac["captured"] == 10 and ac["within_budget"] >= 9
         and near >= 7 else 1)
PY
check "held-out Venus counts" $? "fewer than 10 captured, 9 within budget or 7 within 5 %"
finish
