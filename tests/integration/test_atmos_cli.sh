#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `edl atmos` through the real CLI: every body prints a CSV profile with the documented header,
# one row per altitude, positive density/pressure/temperature/speed of sound, mean density
# falling with height, envelopes ordered; the same seed gives the same perturbed profile and
# another seed another; bad input exits 2 with a message and prints no CSV. Then the plant
# wiring: a mean-atmosphere run has density_ratio 1 and no wind in trajectory.csv, the
# perturbed one (scenarios/mer_dispersed.yaml) varies both and its airspeed differs from the
# planet-relative speed.
# usage: test_atmos_cli.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"
header="altitude_m,density_kgm3,pressure_pa,temperature_k,speed_of_sound_mps,density_mean_kgm3,density_low3_kgm3,density_low1_kgm3,density_high1_kgm3,density_high3_kgm3,density_ratio,wind_east_mps,wind_north_mps,mol_weight_kgkmol,pressure_scale_height_m,density_scale_height_m,sigma_density_frac,h2_mole_pct,he_mole_pct,ch4_mole_pct,n2_mole_pct,o2_mole_pct,ar_mole_pct,co2_mole_pct"

# body and a range inside its model
for spec in earth:0:120:5 mars:0:120:5 venus:0:150:5 titan:0:1000:50 neptune:-50:1000:25 \
            uranus:-50:1000:25 jupiter:-100:1000:25 saturn:-50:1000:25; do
  body=${spec%%:*}
  range=${spec#*:}
  "$edl" atmos "$body" --alt-km "$range" --winds mean >"$work/$body.csv" 2>"$work/$body.err"
  check "$body exit" $? "$(cat "$work/$body.err")"
  [ "$(head -1 "$work/$body.csv")" = "$header" ]; check "$body header" $? "$(head -1 "$work/$body.csv")"
  IFS=: read -r from to step <<<"$range"
  want=$(( (to - from) / step + 1 ))
  rows=$(($(wc -l <"$work/$body.csv") - 1))
  [ "$rows" -eq "$want" ]; check "$body rows" $? "$rows rows, want $want"
  awk -F, 'NR > 1 {
      if (!($2 > 0 && $3 > 0 && $4 > 0 && $5 > 0)) { print "non-positive state at " $1; bad = 1 }
      if (NR > 2 && !($6 < prev)) { print "mean density does not fall at " $1; bad = 1 }
      if (!($7 <= $8 && $8 <= $6 && $6 <= $9 && $9 <= $10 && $7 >= 0.1 * $6 * 0.999999)) {
        print "envelope order at " $1; bad = 1 }
      prev = $6 }
    END { exit bad }' "$work/$body.csv" >"$work/$body.awk"
  check "$body values" $? "$(head -3 "$work/$body.awk")"
done

# Perturbed profiles: reproducible by seed, different across seeds, ratio != 1 somewhere.
"$edl" atmos mars --alt-km 0:120:2 --mode perturbed --seed 11 --winds perturbed >"$work/p1.csv"
"$edl" atmos mars --alt-km 0:120:2 --mode perturbed --seed 11 --winds perturbed >"$work/p2.csv"
"$edl" atmos mars --alt-km 0:120:2 --mode perturbed --seed 12 --winds perturbed >"$work/p3.csv"
cmp -s "$work/p1.csv" "$work/p2.csv"; check "same seed same profile" $? "differs"
cmp -s "$work/p1.csv" "$work/p3.csv"; [ $? -ne 0 ]; check "new seed new profile" $? "identical"
awk -F, 'NR > 1 && ($11 < 0.999 || $11 > 1.001) { n++ } END { exit !(n > 10) }' "$work/p1.csv"
check "perturbed ratio" $? "density_ratio stays 1"
"$edl" atmos mars --alt-km 0:120:2 --mode perturbed --seed 11 --rpscale 0 >"$work/p0.csv"
awk -F, 'NR > 1 && $11 != "1.000000" { n++ } END { exit n > 0 }' "$work/p0.csv"
check "rpscale 0 is the mean" $? "density_ratio != 1"

# Bad input: exit 2, message on stderr, nothing on stdout.
bad_case() {
  local name=$1 want=$2
  shift 2
  "$edl" "$@" >"$work/bad.out" 2>"$work/bad.err"; rc=$?
  check "$name exit" $([ $rc -eq 2 ]; echo $?) "exit $rc"
  grep -qF -- "$want" "$work/bad.err"; check "$name message" $? "stderr: $(cat "$work/bad.err")"
  [ ! -s "$work/bad.out" ]; check "$name no output" $? "stdout not empty"
}
bad_case "unknown body" "unknown body 'pluto'" atmos pluto --alt-km 0:10:1
bad_case "no atmosphere" "edl atmos: unknown body 'moon'" atmos moon --alt-km 0:10:1
bad_case "above table" "the jupiter model covers -100 to 1000 km" atmos jupiter --alt-km 0:1200:100
bad_case "below table" "the venus model covers -5 to 200 km" atmos venus --alt-km -10:10:5
bad_case "bad range" "--alt-km 10:0:1: bad value" atmos mars --alt-km 10:0:1
bad_case "bad mode" "--mode wild: bad value" atmos mars --alt-km 0:10:1 --mode wild
bad_case "fminmax on mars" "fminmax exists only for titan and neptune" atmos mars --alt-km 0:10:1 --fminmax 0.5
bad_case "rpscale range" "rpscale must be in 0..2" atmos titan --alt-km 0:10:1 --rpscale 3
bad_case "missing range" "--alt-km FROM:TO:STEP is required" atmos mars

# A scenario whose auxiliary profile is malformed: exit 2, file:line message, nothing written.
sed -e "s|^  model: mars\$|  model: mars\n  profile: {file: $src/tests/unit/atmos/fixtures/aux/bad_row.txt, near_deg: 1, far_deg: 2}|" \
  "$src/scenarios/mer_ballistic.yaml" >"$work/bad_profile.yaml"
for cmd in validate run; do
  if [ "$cmd" = validate ]; then
    "$edl" validate "$work/bad_profile.yaml" >/dev/null 2>"$work/bp.err"; rc=$?
  else
    "$edl" run "$work/bad_profile.yaml" --out "$work/bad_profile_out" >/dev/null 2>"$work/bp.err"; rc=$?
  fi
  check "bad profile $cmd exit" $([ $rc -eq 2 ]; echo $?) "exit $rc"
  grep -qF "atmosphere: $src/tests/unit/atmos/fixtures/aux/bad_row.txt:3: expected 8 numbers" "$work/bp.err"
  check "bad profile $cmd message" $? "$(cat "$work/bp.err")"
done
[ ! -e "$work/bad_profile_out" ]; check "bad profile wrote nothing" $? "output folder exists"

# Plant wiring through edl run.
for name in mer_ballistic mer_dispersed; do
  "$edl" run "$src/scenarios/$name.yaml" --out "$work/$name" --quiet >/dev/null 2>&1
  check "$name run" $? "exit status"
done
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { if ($c["density_ratio"] != 1 || $c["wind_east_mps"] != 0 || $c["wind_north_mps"] != 0 ||
        $c["airspeed_mps"] != $c["velocity_mps"]) bad++ }
  END { exit bad > 0 }' "$work/mer_ballistic/trajectory.csv"
check "mean run: ratio 1, no wind" $? "columns vary"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { r = $c["density_ratio"]; if (r < 0.999 || r > 1.001) nr++
    if ($c["wind_east_mps"] != 0 && $c["wind_north_mps"] != 0) nw++
    if ($c["airspeed_mps"] != $c["velocity_mps"]) na++; n++ }
  END { exit !(nr > n / 2 && nw == n && na == n) }' "$work/mer_dispersed/trajectory.csv"
check "perturbed run: ratio, winds, airspeed" $? "columns do not vary"

finish
