#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The human-class Mars entry-to-touchdown scenario through the real CLI (report §5.2.3,
# §5.4.1): the physics the run must show, from its own outputs.
#  * constant-deceleration entry: in decel_hold, 40 s after capture, the sensed g-load stays
#    within 2.0 +- 0.2 g (bank reversals through lift up dip it by up to ~0.15 g);
#  * bank pseudo-controller: |CTRL_BNKDOT| <= CTRL_MAXRATE (20 deg/s) on every row;
#  * gravity turn: ETA <= 1; at the hold transition the altitude is GT_HTARG (20 m) within 1 m
#    and the speed below 2 * GT_VTARG; touchdown at GT_VTARG (2.5 m/s) within 0.1 m/s;
#  * propellant bookkeeping: propellant_used_kg (the mass state) equals the plant's independent
#    sum of T dt / (g0 Isp) to 1e-6 kg;
#  * the summary reports peak g, touchdown speed, propellant and phase times.
# usage: test_entry_to_touchdown.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$edl" run "$src/scenarios/mars_human_entry_to_touchdown.yaml" --out "$work/run" --quiet \
  >"$work/log" 2>&1 || { echo "FAIL: run exited $?"; cat "$work/log"; exit 1; }
/usr/bin/python3 - "$work/run" <<'PY'
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/fsw.csv")))
s = json.load(open(f"{d}/summary.json"))
fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        fails.append(what)
hold = [r for r in rows if r["phase"] == "2"]
t0 = float(hold[0]["time_s"])
g = [float(r["nav_sensed_accel_g"]) for r in hold if float(r["time_s"]) > t0 + 40.0]
check(len(g) > 100 and min(g) > 1.8 and max(g) < 2.2,
      f"decel hold g-load in [{min(g):.3f}, {max(g):.3f}] within 2.0 +- 0.2 g")
rate = max(abs(float(r["ctrl_bnkdot_dps"])) for r in rows)
check(rate <= 20.0 + 1e-9, f"max |CTRL_BNKDOT| {rate:.6f} deg/s <= 20")
eta = max(float(r["eta"]) for r in rows)
check(eta <= 1.0, f"max ETA {eta:.4f} <= 1")
first_hold = next(r for r in rows if r["gt_mode"] == "2")
h, v = float(first_hold["nav_altitude_m"]), float(first_hold["nav_velocity_mps"])
check(abs(h - 20.0) < 1.0 and v < 5.0, f"hold starts at {h:.2f} m, {v:.2f} m/s (GT_HTARG 20 m)")
td = s["touchdown"]["speed_mps"]
check(abs(td - 2.5) < 0.1, f"touchdown speed {td:.3f} m/s (GT_VTARG 2.5)")
used, integral = s["propellant_used_kg"], s["propellant_flow_integral_kg"]
check(used > 0 and abs(used - integral) < 1e-6, f"propellant {used:.6f} kg = integral {integral:.6f} kg")
check(s["peak"]["sensed_accel_g"] < 4.0, f"peak {s['peak']['sensed_accel_g']:.3f} g < 4 g crew limit")
need = ["entry", "decel_hold", "lift_up", "heading_align", "powered_descent", "terminal_hold"]
check(all(p in s["phases"] for p in need), "phases " + ", ".join(
    f"{p} {s['phases'][p]['start_time_s']:.1f} s" for p in need if p in s["phases"]))
check(s["jettisoned_kg"] == 8000.0, "aeroshell jettison of 8000 kg at ignition")
print(f"{len(fails)} failed")
sys.exit(1 if fails else 0)
PY
