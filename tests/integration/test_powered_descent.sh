#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# E-guidance powered descent to the target (fsw/guidance/powered_descent/,
# docs/guidance/powered-descent.md) through the real CLI, from the runs' own outputs:
#  * mars_human_npc_terminal (NPC entry, then E-guidance from ignition to touchdown) in-process
#    and over DDS: byte-identical trajectory.csv and fsw.csv;
#  * its touchdown within 0.2 m of the target (measured 0.09 m; goal 100 m), at 0.3-1.2 m/s
#    down (measured 0.56; goal <= 3) and <= 0.15 m/s horizontal (measured 0.075; goal <= 1);
#  * the throttle within [throttle_min 0.05, 1] in every burning fsw.csv row and every thrusting
#    trajectory.csv row; the law's time to go never grows during the burn and reaches 0 (the
#    frozen profile of the last tgo_min_s); the throttle changes between the 1 Hz guidance
#    cycles (the module's frame step, run by the partition every 50 Hz frame);
#  * propellant: the mass state equals the plant's sum of T dt / (g0 Isp) to 1e-6 kg and the
#    trajectory's own integral of thrust_n / (g0 Isp) within one output interval of the largest
#    flow (56.6 kg: the ignition edge between 10 Hz rows);
#  * mars_human_entry_to_touchdown_eguidance (the gravity-turn scenario's entry with E-guidance)
#    within 0.7 m (measured 0.32 m), <= 1.3 m/s down, <= 0.4 m/s horizontal; its propellant is
#    printed against the gravity turn's on the same entry (mars_human_entry_to_touchdown);
#  * the same at +3 sigma density (the plant's high3), 30 km short at 6.8 km: the ignition
#    backstop (a braking burn's altitude loss) lights the engines at 2.56 km and it lands within
#    0.7 m (measured 0.36 m), <= 1.3 m/s down (0.65), <= 0.45 m/s horizontal (0.22).
# usage: test_powered_descent.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/integration/check_lib.sh"
for t in inproc dds; do
  "$edl" run "$src/scenarios/mars_human_npc_terminal.yaml" --out "$work/$t" --transport $t --quiet \
    >"$work/$t.log" 2>&1
  check "run over $t" $? "$(tail -5 "$work/$t.log")"
done
for s in mars_human_entry_to_touchdown mars_human_entry_to_touchdown_eguidance; do
  "$edl" run "$src/scenarios/$s.yaml" --out "$work/$s" --transport inproc --quiet >"$work/$s.log" 2>&1
  check "run $s" $? "$(tail -5 "$work/$s.log")"
done
mkdir -p "$work/scn" && ln -s "$(cd "$src" && pwd)/data" "$work/data" # the mass model: ../data/
sed 's/^  model: mars$/  model: mars\n  perturbation: {mode: high3}/' \
  "$src/scenarios/mars_human_entry_to_touchdown_eguidance.yaml" >"$work/scn/high3.yaml"
"$edl" run "$work/scn/high3.yaml" --out "$work/high3" --transport inproc --quiet \
  >"$work/high3.log" 2>&1
check "run at +3 sigma density" $? "$(tail -5 "$work/high3.log")"
mkdir -p "$work/ref" && cp "$work/inproc/"*.csv "$work/ref/"
same_as_ref "dds" "$work/dds"
/usr/bin/python3 - "$work/inproc" "$work/mars_human_entry_to_touchdown" \
  "$work/mars_human_entry_to_touchdown_eguidance" "$work/high3" <<'PY'
import csv, json, sys
d, gt, eg, hi = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
s = json.load(open(f"{d}/summary.json"))
rows = list(csv.DictReader(open(f"{d}/fsw.csv")))
tr = list(csv.DictReader(open(f"{d}/trajectory.csv")))
fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        fails.append(what)
miss = s["target"]["miss_distance_m"]
td = s["touchdown"]
vz, vh = td["vertical_speed_mps"], td["horizontal_speed_mps"]
check(s["stop_reason"] == "altitude_m", f"stopped on the ground ({s['stop_reason']})")
check(miss <= 0.2, f"miss {miss:.3f} m <= 0.2 m (goal 100 m)")
check(0.3 <= vz <= 1.2, f"touchdown {vz:.3f} m/s down in [0.3, 1.2] (goal <= 3)")
check(vh <= 0.15, f"touchdown {vh:.4f} m/s horizontal <= 0.15 (goal <= 1)")
burn = [r for r in rows if r["pd_mode"] == "1"]
first = rows.index(burn[0])
check(all(r["pd_mode"] == "1" for r in rows[first:]), "ignition latched")
thr = [float(r["pd_throttle"]) for r in burn if float(r["nav_altitude_m"]) > 0.0]
check(len(thr) > 100 and min(thr) >= 0.05 - 1e-12 and max(thr) <= 1.0 + 1e-12,
      f"fsw.csv throttle in [{min(thr):.4f}, {max(thr):.4f}] within [0.05, 1] ({len(thr)} rows)")
thrust = [float(r["thrust_n"]) for r in tr if float(r["thrust_n"]) > 0.0]
check(min(thrust) >= 0.05 * 2e6 - 1e-6 and max(thrust) <= 2e6 + 1e-6,
      f"trajectory thrust in [{min(thrust):.0f}, {max(thrust):.0f}] N within [1e5, 2e6]")
inside = [(a, b) for a, b in zip(burn, burn[1:]) if float(b["time_s"]) % 1.0 != 0.0]
moved = sum(1 for a, b in inside if a["pd_throttle"] != b["pd_throttle"])
check(moved > 0.8 * len(inside),
      f"frame step: the throttle moves between 1 Hz guidance cycles ({moved} of {len(inside)} rows)")
tgo = [float(r["pd_tgo_s"]) for r in burn]
check(all(a >= b for a, b in zip(tgo, tgo[1:])) and tgo[-1] == 0.0,
      f"tgo falls from {tgo[0]:.2f} s to 0 without growing")
used, flow = s["propellant_used_kg"], s["propellant_flow_integral_kg"]
check(abs(used - flow) < 1e-6, f"propellant {used:.6f} kg = plant flow integral {flow:.6f} kg")
t = [float(r["time_s"]) for r in tr]
T = [float(r["thrust_n"]) for r in tr]
g0isp = 9.80665 * 360.0
integ = sum(0.5 * (T[i] + T[i + 1]) * (t[i + 1] - t[i]) for i in range(len(t) - 1)) / g0isp
drop = float(tr[0]["mass_kg"]) - float(tr[-1]["mass_kg"])
check(abs(integ - used) <= 2e6 / g0isp * 0.1 and abs(drop - used) < 1e-3,
      f"trajectory: integral of T/(g0 Isp) {integ:.1f} kg, mass drop {drop:.3f} kg, used {used:.1f} kg")
g = json.load(open(f"{gt}/summary.json"))
e = json.load(open(f"{eg}/summary.json"))
em, etd = e["target"]["miss_distance_m"], e["touchdown"]
check(em <= 0.7 and etd["vertical_speed_mps"] <= 1.3 and etd["horizontal_speed_mps"] <= 0.4,
      f"theoretical entry + E-guidance: miss {em:.3f} m, {etd['vertical_speed_mps']:.3f} m/s down, "
      f"{etd['horizontal_speed_mps']:.3f} m/s horizontal")
h = json.load(open(f"{hi}/summary.json"))
hm, htd = h["target"]["miss_distance_m"], h.get("touchdown", {"vertical_speed_mps": 1e9,
                                                            "horizontal_speed_mps": 1e9})
hign = h["phases"]["powered_descent"]["altitude_m"]
check(hm <= 0.7 and htd["vertical_speed_mps"] <= 1.3 and htd["horizontal_speed_mps"] <= 0.45
      and 2000.0 < hign < 3000.0,
      f"+3 sigma density: ignition at {hign:.0f} m, miss {hm:.3f} m, "
      f"{htd['vertical_speed_mps']:.3f} m/s down, {htd['horizontal_speed_mps']:.3f} m/s horizontal")
gp, ep = g["propellant_used_kg"], e["propellant_used_kg"]
print(f"same entry: gravity turn {gp:.1f} kg, miss {g['target']['miss_distance_m']:.0f} m, "
      f"{g['touchdown']['speed_mps']:.2f} m/s; E-guidance {ep:.1f} kg (x{ep / gp:.3f}), miss {em:.2f} m")
print(f"{len(fails)} failed")
sys.exit(1 if fails else 0)
PY
check "landing checks" $? "see above"
finish
