#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every shipped scenario through the real CLI, in two kinds of ctest entries:
#   inproc K N  the scenarios K, K+N, K+2N, ... (sorted, from 0) over the in-process transport:
#               exit 0, the three outputs present with the docs/design.md §9 columns,
#               summary.json equal to its golden (tests/regression/<scenario>.json), and
#               trajectory.csv and fsw.csv byte-identical to the reviewed digests in
#               tests/regression/csv_digests.sha256 (tests/regression/make_csv_digests.sh);
#   dds         one scenario of each guidance family (the FSW modes flown: guidance, terminal
#               guidance, navigation, controller) over the default transport (edl-plant and
#               edl-fsw processes over Cyclone DDS), whole: exit 0, its golden, and both files
#               byte-identical to the same digests, so bit-identical to the in-process run
#               (lockstep results do not depend on the transport, docs/design.md §3). A family
#               of the shipped scenarios without a scenario here fails the test.
# usage: test_scenarios.sh EDL_BINARY SOURCE_DIR inproc SHARD SHARDS | dds
set -u
edl=$1
src=$2
kind=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"
required="time_s altitude_m latitude_deg longitude_deg velocity_mps fpa_deg azimuth_deg mach dynamic_pressure_pa sensed_accel_g density_kgm3 bank_deg alpha_deg mass_kg heat_rate_wm2 density_ratio wind_east_mps wind_north_mps airspeed_mps"
# The DDS representative of each family: its quickest scenario over DDS under ASan
# (docs/testing.md#regression-goldens-and-digests).
dds_scenarios="earth_aerocapture earth_circular_orbit mer_aero_db pioneer_venus_probe
  mars_human_entry_to_touchdown mars_human_entry_to_touchdown_eguidance
  mars_human_entry_to_touchdown_imu_radar msl_npc_precision_landing mars_human_npc_terminal
  msl_npc_precision_landing_imu_radar venus_fnpag_aerocapture stardust_earth_return
  venus_drag_modulation"

# fly NAME TRANSPORT: the run, its outputs, golden and digests.
fly() {
  name=$1 transport=$2
  scn=$src/scenarios/$name.yaml out=$work/$name
  "$edl" run "$scn" --transport "$transport" --out "$out" >"$work/$name.log" 2>&1; rc=$?
  check "$name exit" $([ $rc -eq 0 ]; echo $?) "exit $rc: $(tail -3 "$work/$name.log")"
  for f in trajectory.csv fsw.csv summary.json; do
    [ -s "$out/$f" ]; check "$name $f" $? "missing or empty"
  done
  grep -q "\"transport\":	\"$transport\"" "$out/summary.json"; check "$name over $transport" $? "not a $transport run"
  /usr/bin/python3 "$src/tests/regression/check_summary.py" "$src/tests/regression/$name.json" \
    "$out/summary.json" >"$work/$name.golden" 2>&1
  check "$name golden" $? "$(grep -v passed "$work/$name.golden")"
  for f in trajectory.csv fsw.csv; do
    want=$(grep "  $name/$f\$" "$src/tests/regression/csv_digests.sha256" | cut -d' ' -f1)
    got=$(sha256sum <"$out/$f" | cut -d' ' -f1)
    [ -n "$want" ] && [ "$got" = "$want" ]
    check "$name $f over $transport matches its digest (the in-process bytes)" $? \
      "sha256 $got, golden ${want:-missing} (tests/regression/make_csv_digests.sh)"
  done
}

case $kind in
inproc)
  shard=$4 shards=$5
  i=0
  for scn in "$src"/scenarios/*.yaml; do
    name=$(basename "$scn" .yaml)
    [ $((i % shards)) -eq "$shard" ] || { i=$((i + 1)); continue; }
    i=$((i + 1))
    fly "$name" inproc
    header=$(head -1 "$work/$name/trajectory.csv" | tr ',' ' ')
    for col in $required; do
      echo " $header " | grep -q " $col "; check "$name column $col" $? "not in trajectory.csv header"
    done
    rows=$(($(wc -l <"$work/$name/trajectory.csv") - 1))
    check "$name rows" $([ "$rows" -ge 10 ]; echo $?) "only $rows rows"
  done
  check "shard $shard of $shards has scenarios" $([ "$i" -gt "$shard" ]; echo $?) "none"
  ;;
dds)
  # every family of the shipped scenarios has its DDS representative, and each is shipped
  missing=$(/usr/bin/python3 - "$src" $dds_scenarios <<'PY'
import glob, os, sys, yaml
src, listed = sys.argv[1], set(sys.argv[2:])
def family(path):
    fsw = yaml.safe_load(open(path)).get("fsw", {})
    return tuple((fsw.get(k) or {}).get("mode", "-") if isinstance(fsw.get(k), dict) else "-"
                 for k in ("guidance", "terminal_guidance", "navigation", "controller"))
fams = {}
for p in sorted(glob.glob(os.path.join(src, "scenarios", "*.yaml"))):
    fams.setdefault(family(p), []).append(os.path.basename(p)[:-5])
shipped = {n for names in fams.values() for n in names}
for name in sorted(listed - shipped):
    print(f"{name}: not a shipped scenario")
for fam, names in fams.items():
    if not listed & set(names):
        print(f"family {'/'.join(fam)} ({' '.join(names)}) has no DDS scenario")
PY
)
  check "every guidance family over DDS" $([ -z "$missing" ]; echo $?) "$missing"
  for name in $dds_scenarios; do
    fly "$name" dds
  done
  ;;
*)
  echo "usage: test_scenarios.sh EDL_BINARY SOURCE_DIR inproc SHARD SHARDS | dds" >&2
  exit 2
  ;;
esac

finish
