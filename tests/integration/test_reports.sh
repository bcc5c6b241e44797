#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The HTML reports (docs/reports.md) end to end: flies three small campaigns (8 MER-like
# ballistic trials; 6 NPC landing trials, for the footprint; 6 Mars aerocapture trials) and one
# whose dispersed mass makes some trials `error`, and three runs
# (mars_human_entry_to_touchdown: phases, reversals, a gravity-turn burn;
# msl_npc_precision_landing: NPC; mars_aerocapture: HYPAS), makes their reports with
# tools/plot/mc_report.py and run_report.py, and opens each report.html in headless Chromium:
# the page loads, writes no console message (it writes one per bad image, Chromium prints
# them as CONSOLE lines), and every <img> decodes with bytes matching its SHA-256
# (the page's script writes body data-images="good/total"); the expected figures are there
# and nothing is fetched from outside. A copy of a report with one embedded image damaged must
# fail the same check. Bad input: a missing file is named, exit 2.
# Needs the Debian package chromium (scripts/bootstrap). usage: test_reports.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
py=/usr/bin/python3
plot="$src/tools/plot"
fixtures="$src/tests/integration/fixtures"
. "$src/tests/integration/check_lib.sh"
if ! command -v chromium >/dev/null; then
  echo "FAIL: chromium not found: the report test needs headless Chromium (Debian package" \
    "chromium, installed by scripts/bootstrap)"
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export HOME=${HOME:-$work}

fly() { # NAME COMMAND...: runs an edl command quietly, a check on its exit status
  local name=$1
  shift
  "$@" >"$work/$name.log" 2>&1
  local rc=$?
  check "$name" $rc "exit status $rc ($(tail -3 "$work/$name.log"))"
}
expect() { # NAME DETAIL COMMAND...: a check that the command succeeds
  local name=$1 detail=$2
  shift 2
  "$@"
  check "$name" $? "$detail"
}
refute() { # NAME DETAIL COMMAND...: a check that the command fails
  local name=$1 detail=$2
  shift 2
  ! "$@"
  check "$name" $? "$detail"
}
fly mc_mer "$edl" mc "$src/scenarios/mer_ballistic.yaml" \
  --dispersions "$fixtures/report_mer_dispersions.yaml" --trials 8 --jobs 2 --out "$work/mc_mer" --quiet
fly mc_msl "$edl" mc "$src/scenarios/msl_npc_precision_landing.yaml" \
  --dispersions "$fixtures/report_msl_dispersions.yaml" --trials 6 --jobs 2 --out "$work/mc_msl" --quiet
fly mc_ac "$edl" mc "$src/scenarios/mars_aerocapture.yaml" \
  --dispersions "$fixtures/report_aerocapture_dispersions.yaml" --trials 6 --jobs 2 --out "$work/mc_ac" --quiet
fly mc_err "$edl" mc "$src/scenarios/mer_ballistic.yaml" \
  --dispersions "$fixtures/report_error_dispersions.yaml" --trials 4 --jobs 2 --out "$work/mc_err" --quiet
fly run_human "$edl" run "$src/scenarios/mars_human_entry_to_touchdown.yaml" --transport inproc \
  --out "$work/run_human" --quiet
fly run_npc "$edl" run "$src/scenarios/msl_npc_precision_landing.yaml" --transport inproc \
  --out "$work/run_npc" --quiet
fly run_ac "$edl" run "$src/scenarios/mars_aerocapture.yaml" --transport inproc \
  --out "$work/run_ac" --quiet

for d in mc_mer mc_msl mc_ac mc_err; do
  fly "mc_report $d" "$py" "$plot/mc_report.py" "$work/$d"
done
for d in run_human run_npc run_ac; do
  fly "run_report $d" "$py" "$plot/run_report.py" "$work/$d"
done

# page_check HTML: Chromium loads the page; 0 when every image is good and the console silent.
page_check() {
  local html=$1 out=$work/chromium.$$ n got
  n=$(n_img "$html")
  timeout 120 chromium --headless --disable-gpu --no-sandbox --user-data-dir="$work/profile" \
    --dump-dom --enable-logging=stderr --v=0 --virtual-time-budget=10000 "file://$html" \
    >"$out.dom" 2>"$out.err"
  local rc=$?
  got=$(grep -o 'data-images="[0-9]*/[0-9]*"' "$out.dom" | head -1)
  page_detail="chromium exit $rc, $got, $n <img> in the file; console: $(grep ':CONSOLE' "$out.err" | head -3)"
  [ "$rc" -eq 0 ] && [ "$n" -gt 0 ] && [ "$got" = "data-images=\"$n/$n\"" ] &&
    ! grep -q ':CONSOLE\|Uncaught' "$out.err"
}
# has_figures HTML NAME...: every named PNG is an <img> of the page
has_figures() {
  local html=$1 missing=""
  shift
  for f in "$@"; do grep -q "alt=\"$f\"" "$html" || missing="$missing $f"; done
  expect "$(basename "$(dirname "$html")"): figures" "missing:$missing" [ -z "$missing" ]
}
n_img() { grep -o '<img ' "$1" | wc -l; }
for d in mc_mer mc_msl mc_ac mc_err run_human run_npc run_ac; do
  html="$work/$d/report.html"
  [ -f "$html" ] || { check "$d: report.html" 1 "not written"; continue; }
  page_check "$html"
  check "$d: page in Chromium" $? "$page_detail"
  refute "$d: self-contained" "refers to an outside resource" \
    grep -Eq '(src|href)="(https?:)?//|<link|<script src' "$html"
done

# the figures each report must have (histogram and envelope names: tools/plot/mc_report.py)
has_figures "$work/mc_mer/report.html" hist_peak_sensed_accel_g.png hist_peak_heat_rate_wm2.png \
  hist_peak_dynamic_pressure_pa.png envelope_alt_vel.png envelope_g_load.png
has_figures "$work/mc_msl/report.html" footprint.png hist_target_miss_distance_m.png \
  envelope_alt_vel.png envelope_g_load.png
has_figures "$work/run_human/report.html" trajectory.png bank.png engines.png guidance_theoretical.png
has_figures "$work/mc_ac/report.html" aerocapture.png hist_aerocapture_dv_total_mps.png \
  envelope_alt_vel.png envelope_g_load.png
has_figures "$work/run_npc/report.html" trajectory.png bank.png guidance_npc.png
has_figures "$work/run_ac/report.html" trajectory.png bank.png guidance_hypas.png
n=$(n_img "$work/run_human/report.html")
expect "run_human: 4 figures" "$n" [ "$n" -eq 4 ]
n=$(n_img "$work/run_npc/report.html")
expect "run_npc: 3 figures (no engines, no other mode)" "$n" [ "$n" -eq 3 ]
n=$(n_img "$work/run_ac/report.html")
expect "run_ac: 3 figures (no engines, no other mode)" "$n" [ "$n" -eq 3 ]
refute "mc_mer: no footprint (no target columns)" "footprint drawn" \
  grep -q 'alt="footprint.png"' "$work/mc_mer/report.html"
# the HYPAS apoapsis panel: the Keplerian apoapsis of the last state is summary.json's
diff_m=$(grep -o 'orbit.apoapsis_alt_m by [-0-9.e+]* m' "$work/run_ac/report.html" | awk '{print $3}')
expect "run_ac: osculating apoapsis at the stop within 1 m of summary.json" "difference '$diff_m'" \
  "$py" -c "import sys; sys.exit(0 if abs(float(sys.argv[1])) < 1.0 else 1)" "${diff_m:-nan}"

# the tables: header, inputs, criteria with their intervals, the error trials one row each
"$py" - "$work" <<'PY'
import json, sys, re, html
w = sys.argv[1]
fails = []
def check(ok, what):
    if not ok:
        fails.append(what)
        print("FAIL: " + what)
for d in ("mc_mer", "mc_msl", "mc_ac", "mc_err"):
    c = json.load(open(f"{w}/{d}/campaign.json"))
    page = html.unescape(open(f"{w}/{d}/report.html", encoding="utf-8").read())
    check(c["campaign"]["config_hash"] in page, f"{d}: config hash in the header")
    t = c["trials"]
    check(f"{t['total']} total: {t['completed']} completed, {t['failed']} failed, "
          f"{t['error']} error" in page, f"{d}: trial counts in the header")
    for name in c["inputs"]:
        check(f"<td class=\"text\">{name}</td>" in page, f"{d}: input {name} in the table")
    for s in c.get("success", []):
        lo, hi = s["ci95"]
        check(s["criterion"] in page and f"[{lo:.4g}, {hi:.4g}]" in page,
              f"{d}: criterion {s['criterion']} with its interval")
    rows = re.findall(r'<td class="text">(error|failed)</td>', page)
    check(len(rows) == t["failed"] + t["error"], f"{d}: {len(rows)} failed/error rows, "
          f"campaign.json {t['failed'] + t['error']}")
c = json.load(open(f"{w}/mc_err/campaign.json"))
check(c["trials"]["error"] >= 1, "mc_err: the fixture makes at least one error trial")
ac = json.load(open(f"{w}/mc_ac/campaign.json")).get("aerocapture", {})
page = html.unescape(open(f"{w}/mc_ac/report.html", encoding="utf-8").read())
check("capture_ci95" in ac and f"ΔV ≤ {ac.get('dv_budget_mps', 0):.4g} m/s" in page,
      "mc_ac: capture and dV-budget fractions")
fp = json.load(open(f"{w}/mc_msl/campaign.json")).get("footprint", {})
check("ellipse_3sigma" in fp and "ellipse_99" in fp, "mc_msl: campaign.json footprint ellipses")
sys.exit(1 if fails else 0)
PY
check "report tables" $? "see above"

# the check can fail: one image of a copy of a report damaged in the middle of its data
"$py" - "$work/run_npc/report.html" "$work/run_npc/damaged.html" <<'PY'
import re, sys
page = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r'data:image/png;base64,([A-Za-z0-9+/=]+)', page)
mid = (m.start(1) + m.end(1)) // 2
open(sys.argv[2], "w", encoding="utf-8").write(page[:mid] + "A" * 64 + page[mid + 64:])
PY
refute "a damaged image fails the page check" "it passed" page_check "$work/run_npc/damaged.html"
case $page_detail in *'data-images="2/3"'*'report: image 1 (trajectory.png)'*) r=0 ;; *) r=1 ;; esac
check "the damaged image is counted and named on the console" $r "$page_detail"

# bad input: the missing file is named, exit 2
mkdir -p "$work/empty"
for t in "mc_report manifest.json" "run_report trajectory.csv"; do
  set -- $t
  "$py" "$plot/$1.py" "$work/empty" >"$work/bad.log" 2>&1
  r=$?
  [ $r -eq 2 ] && grep -q "^$1.py: $work/empty/$2: no such file" "$work/bad.log"
  check "$1: a missing file exits 2 naming it" $? "exit $r: $(cat "$work/bad.log")"
done
finish
