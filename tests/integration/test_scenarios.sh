#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every shipped scenario through the real CLI: exit 0 over the default transport (edl-plant
# and edl-fsw processes over Cyclone DDS), the three outputs present with the docs/design.md §9
# columns, summary.json equal to its golden (tests/regression/<scenario>.json), and a second
# run over the in-process transport bit-identical to the first (lockstep results do not
# depend on the transport, docs/design.md §3), and both files byte-identical to the reviewed digests in
# tests/regression/csv_digests.sha256 (tests/regression/make_csv_digests.sh).
# usage: test_scenarios.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"
required="time_s altitude_m latitude_deg longitude_deg velocity_mps fpa_deg azimuth_deg mach dynamic_pressure_pa sensed_accel_g density_kgm3 bank_deg alpha_deg mass_kg heat_rate_wm2 density_ratio wind_east_mps wind_north_mps airspeed_mps"

for scn in "$src"/scenarios/*.yaml; do
  name=$(basename "$scn" .yaml)
  "$edl" run "$scn" --out "$work/$name" >"$work/$name.log" 2>&1; rc=$?
  check "$name exit" $([ $rc -eq 0 ]; echo $?) "exit $rc: $(tail -3 "$work/$name.log")"
  for f in trajectory.csv fsw.csv summary.json; do
    [ -s "$work/$name/$f" ]; check "$name $f" $? "missing or empty"
  done
  header=$(head -1 "$work/$name/trajectory.csv" | tr ',' ' ')
  for col in $required; do
    echo " $header " | grep -q " $col "; check "$name column $col" $? "not in trajectory.csv header"
  done
  rows=$(($(wc -l <"$work/$name/trajectory.csv") - 1))
  check "$name rows" $([ "$rows" -ge 10 ]; echo $?) "only $rows rows"
  /usr/bin/python3 "$src/tests/regression/check_summary.py" "$src/tests/regression/$name.json" \
    "$work/$name/summary.json" >"$work/$name.golden" 2>&1
  check "$name golden" $? "$(grep -v passed "$work/$name.golden")"
  grep -q '"transport":	"dds"' "$work/$name/summary.json"; check "$name over dds" $? "not a dds run"
  "$edl" run "$scn" --transport inproc --out "$work/${name}_inproc" >/dev/null 2>&1
  for f in trajectory.csv fsw.csv; do
    cmp -s "$work/$name/$f" "$work/${name}_inproc/$f"
    check "$name $f bit-identical over dds and inproc" $? "$(sha256sum "$work/$name/$f" "$work/${name}_inproc/$f")"
    want=$(grep "  $name/$f\$" "$src/tests/regression/csv_digests.sha256" | cut -d' ' -f1)
    got=$(sha256sum <"$work/$name/$f" | cut -d' ' -f1)
    [ -n "$want" ] && [ "$got" = "$want" ]
    check "$name $f matches its digest" $? "sha256 $got, golden ${want:-missing} (tests/regression/make_csv_digests.sh)"
  done
done

finish
