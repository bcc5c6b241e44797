#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# HYPAS aerocapture (issue 9) through the real CLI: each of the five aerocapture scenarios
# leaves the atmosphere captured, with summary.json's aerocapture block (outcome, apoapsis
# error, plane error, correction dV) and the HP_* columns in fsw.csv; the exit apoapsis error
# within the bound this reconstruction reaches on the mean atmosphere (docs/guidance/hypas.md); and
# the sweep script prints its table and summary lines; closed loop across the entry corridor:
# `hypas_sweep.py --corridor` bisects, in each of the mean and +-3 sigma atmospheres, the
# corridor of the same vehicle (steepest angle at which full lift up still reaches the target
# apoapsis, shallowest at which full lift down still captures to it) and flies the guided
# vehicle at 5 angles across it, both edges included. Every case of every body must capture
# within 2 % of the target apoapsis (the issue's bound for the nominal cases). Each part is its
# own ctest entry (parallel ctest balances them): `nominal` the five scenarios and the sweep
# script, `corridor BODY ATMOS` one body's corridor in one atmosphere (mean, low3, high3).
# usage: test_hypas.sh EDL_BINARY SOURCE_DIR nominal | corridor BODY ATMOS
set -u
edl=$1
src=$2
part=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
fail() { failed=1; echo "FAIL: $*"; }

corridor() { # a body across its corridor in one atmosphere, within 2 % of the target apoapsis
  body=$1 atmos=$2
  out=$(/usr/bin/python3 "$src/scripts/hypas_sweep.py" "$src/scenarios/${body}_aerocapture.yaml" \
    --edl "$edl" --corridor --points 5 --atmos "$atmos" --apo-tol-pct 2)
  echo "$out"
  [ "$(echo "$out" | grep -c '^corridor ')" -eq 1 ] || fail "$body $atmos corridor: not 1 corridor"
  [ "$(echo "$out" | awk '$5 == "captured"' | wc -l)" -eq 5 ] || fail "$body $atmos corridor: not 5 rows"
  echo "$out" | grep -q '^captured 100.00 %' || fail "$body $atmos corridor: not all captured"
  echo "$out" | grep -q "^within 2 % of the target apoapsis 100.00 %" ||
    fail "$body $atmos corridor: apoapsis error above 2 %"
}
usage="usage: test_hypas.sh EDL_BINARY SOURCE_DIR nominal | corridor BODY mean|low3|high3"
case $part in
nominal) ;;
corridor)
  [ -f "$src/scenarios/${4:-}_aerocapture.yaml" ] || { echo "test_hypas.sh: no body ${4:-}; $usage" >&2; exit 2; }
  case ${5:-} in mean | low3 | high3) ;; *) echo "test_hypas.sh: atmosphere '${5:-}'; $usage" >&2; exit 2 ;; esac
  corridor "$4" "$5"
  [ $failed -eq 0 ] && echo "hypas: $4 corridor in the $5 atmosphere passed"
  exit $failed
  ;;
*) echo "$usage" >&2; exit 2 ;;
esac

# scenario  |apoapsis error| bound in %
bounds="titan 0.5 earth 0.5 mars 2 neptune 1 venus 0.5"
set -- $bounds
while [ $# -ge 2 ]; do
  name=${1}_aerocapture; bound=$2; shift 2
  "$edl" run "$src/scenarios/$name.yaml" --transport inproc --out "$work/$name" --quiet \
    >"$work/$name.log" 2>&1 || { fail "$name: exit $?: $(tail -2 "$work/$name.log")"; continue; }
  for col in hp_ac_phase hp_bnkcmd_deg hp_cos_phi_cmd hp_ibnknum hp_bnk_sum hp_bnk_rate_dps \
    hp_phi_no_wedge_deg hp_drag_ref_n hp_rdot_ref_mps hp_wedge_deg hp_cp1 hp_cp2 hp_cp3 \
    hp_aimin_deg hp_aimax_deg hp_rho_est_kgm3 hp_hs_est_m hp_href_est_m hp_flag1 hp_iflag_rev; do
    head -1 "$work/$name/fsw.csv" | tr ',' '\n' | grep -qx "$col" || fail "$name: no fsw.csv column $col"
  done
  /usr/bin/python3 - "$work/$name/summary.json" "$bound" <<'PY' || fail "$name: aerocapture block"
import json, sys
s = json.load(open(sys.argv[1]))
a = s["aerocapture"]
bound = float(sys.argv[2])
print("  %s: %s, apoapsis %.1f km (error %.2f %%), plane %.3f deg, dV %.1f m/s" % (
    s["scenario"], a["outcome"], s["orbit"]["apoapsis_alt_m"] / 1e3, a["apoapsis_error_pct"],
    a["plane_error_deg"], a["dv_total_mps"]))
assert s["stop_reason"] == "exit_altitude_m"
assert a["outcome"] == "captured"
assert abs(a["apoapsis_error_pct"]) <= bound, "apoapsis error above %g %%" % bound
parts = a["dv_periapsis_raise_mps"] + a["dv_apoapsis_correction_mps"] + a["dv_plane_change_mps"]
assert abs(parts - a["dv_total_mps"]) < 1e-6
PY
done

out=$(/usr/bin/python3 "$src/scripts/hypas_sweep.py" "$src/scenarios/earth_aerocapture.yaml" \
  --edl "$edl" --fpa-deg=-4.4,-4.6 --atmos mean,high3)
echo "$out"
[ "$(echo "$out" | awk '$5 == "captured"' | wc -l)" -eq 4 ] || fail "sweep: not 4 captured rows"
echo "$out" | grep -q '^captured 100.00 %' || fail "sweep: summary line"
[ $failed -eq 0 ] && echo "hypas: nominal cases and sweep passed"
exit $failed
