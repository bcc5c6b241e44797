#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `edl aero` through the real executable: --info for every model, a CSV row whose header and
# values line up and whose C_A and L/D are the database's, trim output, and bad input (unknown
# model, bad number, missing data folder, use_trim without a trim model) -> exit 2 with a
# clear message. Then dispersions in flight (edl run) and their scenario errors.
# usage: test_aero_cli.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"
col() { # col CSV NAME -> value of column NAME in the second line
  awk -F, -v n="$2" 'NR==1{for(i=1;i<=NF;i++) if($i==n) c=i} NR==2{print $c}' "$1"
}

for m in mer genesis microprobe ellipsled hiad; do
  "$edl" aero $m --info >"$work/info" 2>&1; rc=$?
  check "$m --info exit" $rc "exit $rc"
  grep -q "NOT the NASA" "$work/info"; check "$m --info fidelity note" $? "no fidelity note"
  grep -q "^ranges:" "$work/info"; check "$m --info ranges" $? "no ranges"
done

"$edl" aero mer --mach 25 --velocity-mps 5400 --alpha-deg 0 >"$work/mer.csv"; rc=$?
check "mer csv exit" $rc "exit $rc"
h=$(head -1 "$work/mer.csv" | tr ',' '\n' | wc -l); v=$(sed -n 2p "$work/mer.csv" | tr ',' '\n' | wc -l)
check "mer csv columns" $([ "$h" -eq "$v" ]; echo $?) "header $h, values $v"
ca=$(col "$work/mer.csv" CA_NOM)
check "mer C_A(alpha 0) 1.65-1.70" $(awk -v c="$ca" 'BEGIN{exit !(c > 1.65 && c < 1.70)}'; echo $?) "C_A $ca"
check "mer envelope ok" $([ "$(col "$work/mer.csv" envelope)" = ok ]; echo $?) "envelope flagged"

"$edl" aero mer --mach 25 --velocity-mps 5400 --alpha-deg 5 --xcg-m 0.27 --zcg-m 0.0285 \
  --trim pitch >"$work/trim.csv"; rc=$?
check "trim exit" $rc "exit $rc"
a=$(col "$work/trim.csv" alpha_deg); ld=$(col "$work/trim.csv" L_over_D)
check "trim alpha ~16" $(awk -v a="$a" 'BEGIN{exit !(a > 15 && a < 17)}'; echo $?) "alpha $a"
check "trim L/D ~0.24" $(awk -v l="$ld" 'BEGIN{l = l < 0 ? -l : l; exit !(l > 0.22 && l < 0.26)}'; echo $?) "L/D $ld"
check "trim stable" $([ "$(col "$work/trim.csv" trim)" = "gradient stable" ]; echo $?) "$(col "$work/trim.csv" trim)"

"$edl" aero ellipsled --mach 80 --alpha-deg 100 --ref-length-m 30 >"$work/clip.csv"
env=$(col "$work/clip.csv" envelope)
check "ellipsled clipped flags" $([ "$env" = "mach|alpha" ]; echo $?) "envelope '$env'"

"$edl" aero apollo --mach 5 --alpha-deg 0 >/dev/null 2>"$work/err"; rc=$?
check "unknown model exit 2" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -q "unknown model 'apollo'" "$work/err"; check "unknown model message" $? "$(cat "$work/err")"
"$edl" aero hiad --mach fast --alpha-deg 0 >/dev/null 2>"$work/err"; rc=$?
check "bad number exit 2" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -q -- "--mach: 'fast' is not a number" "$work/err"; check "bad number message" $? "$(cat "$work/err")"
EDL_DATA_DIR="$work/nodata" "$edl" aero hiad --mach 5 --alpha-deg 0 >/dev/null 2>"$work/err"; rc=$?
check "missing table exit 2" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -q "nodata/aero/hiad.txt: cannot open" "$work/err"; check "missing table message" $? "$(cat "$work/err")"

sed '/trim: {mode: pitch/d' "$src/scenarios/hiad_mars_entry.yaml" >"$work/notrim.yaml"
"$edl" validate "$work/notrim.yaml" >/dev/null 2>"$work/err"; rc=$?
check "use_trim without trim exit 2" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -q "fsw.guidance.use_trim: needs a database vehicle.aero with trim.mode set" "$work/err"
check "use_trim without trim message" $? "$(cat "$work/err")"
sed 's/model: hiad/model: hiad\n    body_flap_deg: 10/' "$src/scenarios/hiad_mars_entry.yaml" >"$work/flap.yaml"
"$edl" validate "$work/flap.yaml" >/dev/null 2>"$work/err"; rc=$?
check "flap on hiad exit 2" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -q "vehicle.aero.body_flap_deg: only valid with model: ellipsled" "$work/err"
check "flap on hiad message" $? "$(cat "$work/err")"

# Dispersions in flight: C_A +10 % in every regime decelerates earlier (Mach 1.8 is reached
# higher); C_A is the same at the nose and at the cg, so IDISP_AERO 1 and 2 fly identically.
base="$src/scenarios/mer_aero_db.yaml"
disp="dispersions: {idisp: 2, cat_unc1_mult: 0.1, cat_unc2_mult: 0.1, cat_unc3_mult: 0.1}"
sed "s/aero: {model: mer, xcg_m: 0.7155}/aero: {model: mer, xcg_m: 0.7155, $disp}/" "$base" >"$work/d2.yaml"
sed "s/idisp: 2/idisp: 1/" "$work/d2.yaml" >"$work/d1.yaml"
grep -q "idisp: 2" "$work/d2.yaml"; check "dispersed scenario made" $? "sed did not apply"
for s in base d1 d2; do
  f="$work/$s.yaml"; [ $s = base ] && f=$base
  "$edl" run "$f" --out "$work/run_$s" --quiet >/dev/null 2>&1; rc=$?
  check "run $s exit" $rc "exit $rc"
done
alt() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['final']['altitude_m'])" "$1"; }
a0=$(alt "$work/run_base/summary.json"); a2=$(alt "$work/run_d2/summary.json")
check "C_A +10 %: Mach 1.8 higher" $(awk -v a="$a0" -v b="$a2" 'BEGIN{exit !(b > a + 200)}'; echo $?) "$a0 -> $a2 m"
cmp -s "$work/run_d1/trajectory.csv" "$work/run_d2/trajectory.csv"
check "IDISP_AERO 1 = 2 for C_A only" $? "trajectories differ"
ratio=$(awk -F, 'NR==1{for(i=1;i<=NF;i++){if($i=="ca_nom")n=i; if($i=="ca_dis")d=i}} NR==2{print $d/$n}' "$work/run_d2/aero.csv")
check "aero.csv: CA_DIS = 1.1 CA_NOM" $(awk -v r="$ratio" 'BEGIN{exit !(r > 1.0999999 && r < 1.1000001)}'; echo $?) "ratio $ratio"
[ ! -e "$work/run_base/aero.csv" ] || [ -s "$work/run_base/aero.csv" ]; check "aero.csv written" $? "empty"
sed "s/idisp: 2/idisp: 3/" "$work/d2.yaml" >"$work/bad_idisp.yaml"
"$edl" validate "$work/bad_idisp.yaml" >/dev/null 2>"$work/err"; rc=$?
check "idisp 3 exit 2" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -q "vehicle.aero.dispersions.idisp" "$work/err"; check "idisp 3 message" $? "$(cat "$work/err")"
sed "s/cat_unc1_mult/cat_unc4_mult/" "$work/d2.yaml" >"$work/bad_key.yaml"
"$edl" validate "$work/bad_key.yaml" >/dev/null 2>"$work/err"; rc=$?
check "unknown dispersion key exit 2" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -q "vehicle.aero.dispersions.cat_unc4_mult: unknown key" "$work/err"
check "unknown dispersion key message" $? "$(head -c 200 "$work/err")"

# Trim in flight: at every frame-start sample in the continuum (Kn < 1e-3) the dispersed
# pitching moment at the cg of the flown alpha is zero (solver tolerance 1e-7; the final
# row is the mid-frame stop state and is left out).
"$edl" run "$src/scenarios/msl_trim_lifting.yaml" --out "$work/msl" --quiet >/dev/null 2>&1
worst=$(awk -F, 'NR==1{for(i=1;i<=NF;i++){if($i=="cm_dis")c=i; if($i=="knudsen")k=i}}
  NR>1{if(prev_ok){v=pc<0?-pc:pc; if(v>m)m=v; n++} prev_ok=($k<1e-3); pc=$c}
  END{printf "%d %.3g", n, m}' "$work/msl/aero.csv")
check "trim flown: |C_m,cg| < 1e-7 ($worst)" $(echo "$worst" | awk '{exit !($1 > 1000 && $2 < 1e-7)}'; echo $?) "rows/worst $worst"

finish
