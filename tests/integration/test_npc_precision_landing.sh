#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# NPC precision landing (report §5.2.2) through the real CLI, closed loop, MSL-like reference
# case (scenarios/msl_npc_precision_landing.yaml) and its dispersions:
#  * nominal, the outer loop off as shipped (outer_gain 0): miss at the end of guided entry
#    (12 km) <= 310 m, about twice the measured 152.6 m;
#  * the plant's atmosphere at its -3 sigma / +3 sigma density modes (low3, high3: the FSW
#    table keeps the mean profile) and the vehicle's C_L at +-10 % (L/D +-10 %, the FSW table
#    keeps the nominal): miss within about twice its measured value (below), the density
#    estimate k_rho within 0.002 of its measured value, the L/D estimate within 0.01 of 1 +- 0.1;
#  * the outer loop on (outer_gain 0.3): the nominal still within 310 m (the loop's code path
#    flies); both misses printed (on held-out cases it does not help: docs/guidance/npc.md);
#  * segment 4 flown (scenarios/mars_human_npc_segment4.yaml): the engines start once PC_TRANGE
#    <= PC_ENG_START, thrust = PC_ENG_MULT x 2 MN along -V_rel, the propellant bookkeeping
#    holds (mass lost = propellant used = integral of T/(g0 Isp)), the miss is reported;
#  * every run: |CTRL_BNKDOT| <= 20 deg/s, at least one reversal, the NPC predictions per cycle
#    within the iteration bound (iter_max 4 + 1 reversal prediction).
# The miss is measured independently of the FSW: great circle on the mean sphere from the
# plant's final position (summary.json, geodetic) to the target (geocentric latitude).
# summary.json's target{} (miss on the ellipsoid) is checked against this test's own Vincenty
# inverse, and its latitudes in both conventions against tan(phi_c) = (b/a)^2 tan(phi).
# Prints the dispersion table. usage: test_npc_precision_landing.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
base="$src/scenarios/msl_npc_precision_landing.yaml"
make_case() { # name sed-expression
  sed -e "$2" -e "s/^scenario: .*/scenario: $1/" "$base" >"$work/$1.yaml"
}
make_case nominal 's/^x//'
make_case density_low3 's/^  model: mars$/  model: mars\n  perturbation: {mode: low3}/'
make_case density_high3 's/^  model: mars$/  model: mars\n  perturbation: {mode: high3}/'
# the FSW keeps C_L 0.348 / C_D 1.45 (keys cl, cd) while the plant flies the dispersed C_L
fsw_aero='s/^    npc:$/    npc:\n      cl: 0.348\n      cd: 1.45/'
make_case ld_plus10 "s/cl: 0.348}/cl: 0.3828}/;$fsw_aero"
make_case ld_minus10 "s/cl: 0.348}/cl: 0.3132}/;$fsw_aero"
make_case outer_on 's/^      outer_gain: .*/      outer_gain: 0.3/'
grep -q '^      outer_gain: 0$' "$work/nominal.yaml" && grep -q '^      outer_gain: 0.3$' "$work/outer_on.yaml" ||
  { echo "FAIL: the scenario's outer_gain 0 (outer loop off) not found"; exit 1; }
for c in nominal density_low3 density_high3 ld_plus10 ld_minus10 outer_on; do
  "$edl" run "$work/$c.yaml" --out "$work/$c" --quiet >"$work/$c.log" 2>&1 ||
    { echo "FAIL: $c run exited $?"; cat "$work/$c.log"; exit 1; }
done
cp "$src/scenarios/mars_human_npc_segment4.yaml" "$work/terminal.yaml"
"$edl" run "$work/terminal.yaml" --out "$work/terminal" --quiet >"$work/terminal.log" 2>&1 ||
  { echo "FAIL: terminal run exited $?"; cat "$work/terminal.log"; exit 1; }
/usr/bin/python3 - "$work" <<'PY'
import csv, json, math, sys
w = sys.argv[1]
a, b = 3396190.0, 3376200.0          # Mars ellipsoid (data/planets.txt)
rm = (2 * a + b) / 3
lat_t = math.radians(-4.55)          # geocentric, as the scenario states it
lon_t = math.radians(137.43)
fails = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        fails.append(what)
def miss_of(c, lat_t=lat_t, lon_t=lon_t):
    f = json.load(open(f"{w}/{c}/summary.json"))["final"]
    lat_d = math.radians(f["latitude_deg"])
    lat_c = math.atan2((b * b) / (a * a) * math.sin(lat_d), math.cos(lat_d))
    lon = math.radians(f["longitude_deg"])
    cosd = (math.sin(lat_c) * math.sin(lat_t) +
            math.cos(lat_c) * math.cos(lat_t) * math.cos(lon - lon_t))
    return rm * math.acos(min(1.0, cosd))
def vincenty_m(lat1, lon1, lat2, lon2):
    """Geodesic distance on the ellipsoid (a, b), geodetic latitudes [rad] (Vincenty 1975)."""
    f = (a - b) / a
    u1, u2 = math.atan((1 - f) * math.tan(lat1)), math.atan((1 - f) * math.tan(lat2))
    lam = l = lon2 - lon1
    for _ in range(200):
        sl, cl = math.sin(lam), math.cos(lam)
        ss = math.hypot(math.cos(u2) * sl, math.cos(u1) * math.sin(u2) - math.sin(u1) * math.cos(u2) * cl)
        cs = math.sin(u1) * math.sin(u2) + math.cos(u1) * math.cos(u2) * cl
        sig = math.atan2(ss, cs)
        sa = math.cos(u1) * math.cos(u2) * sl / ss
        c2a = 1 - sa * sa
        c2m = cs - 2 * math.sin(u1) * math.sin(u2) / c2a
        c = f / 16 * c2a * (4 + f * (4 - 3 * c2a))
        prev, lam = lam, l + (1 - c) * f * sa * (sig + c * ss * (c2m + c * cs * (-1 + 2 * c2m * c2m)))
        if abs(lam - prev) < 1e-14:
            break
    u2sq = c2a * (a * a - b * b) / (b * b)
    ka = 1 + u2sq / 16384 * (4096 + u2sq * (-768 + u2sq * (320 - 175 * u2sq)))
    kb = u2sq / 1024 * (256 + u2sq * (-128 + u2sq * (74 - 47 * u2sq)))
    ds = kb * ss * (c2m + kb / 4 * (cs * (-1 + 2 * c2m * c2m) -
                                    kb / 6 * c2m * (-3 + 4 * ss * ss) * (-3 + 4 * c2m * c2m)))
    return b * ka * (sig - ds)
def geodetic_of(lat_c):
    return math.atan2(math.sin(lat_c), (b * b) / (a * a) * math.cos(lat_c))
tgt = json.load(open(f"{w}/nominal/summary.json"))["target"]
fin = json.load(open(f"{w}/nominal/summary.json"))["final"]
lat_g = geodetic_of(lat_t)
check(abs(tgt["target_latc_deg"] - math.degrees(lat_t)) < 1e-9 and
      abs(tgt["target_lat_deg"] - math.degrees(lat_g)) < 1e-9,
      f"summary target latitude {tgt['target_latc_deg']:.6f} deg planetocentric = "
      f"{tgt['target_lat_deg']:.6f} deg geodetic")
def planetocentric_of(lat, h):  # of the point at geodetic latitude lat [rad], altitude h [m]
    n = a * a / math.sqrt((a * math.cos(lat)) ** 2 + (b * math.sin(lat)) ** 2)
    return math.atan2((b * b / (a * a) * n + h) * math.sin(lat), (n + h) * math.cos(lat))
check(abs(tgt["final_lat_deg"] - fin["latitude_deg"]) < 1e-12 and
      abs(math.radians(tgt["final_latc_deg"]) -
          planetocentric_of(math.radians(fin["latitude_deg"]), fin["altitude_m"])) < 1e-12,
      f"summary final latitude {tgt['final_lat_deg']:.6f} deg geodetic = "
      f"{tgt['final_latc_deg']:.6f} deg planetocentric at {fin['altitude_m']:.0f} m")
miss_v = vincenty_m(math.radians(fin["latitude_deg"]), math.radians(fin["longitude_deg"]),
                    lat_g, lon_t)
check(abs(tgt["miss_distance_m"] - miss_v) < 0.01,
      f"summary miss {tgt['miss_distance_m']:.3f} m = this test's Vincenty {miss_v:.3f} m (1 cm)")
check(abs(math.hypot(tgt["downrange_error_m"], tgt["crossrange_error_m"]) - miss_v) < 0.01 * miss_v,
      "summary downrange and crossrange errors compose the miss (1 %)")
print(f"{'case':<14} {'miss_m':>9} {'downrange_m':>12} {'crossrange_m':>12} {'reversals':>9} {'k_rho':>7} {'k_ld':>6}")
# Miss bounds: about twice the measured misses (docs/guidance/npc.md, outer loop off as the
# scenario ships: 152.6, 146.0, 156.1, 158.9, 105.8 m; with it on, nominal 151.2 m), so a
# change that doubles a miss fails while the 200 m PC_RNG_RES deadband still has room.
# Density estimates: the last cycle's k_rho, measured 1.0067 (nominal, mean atmosphere),
# 0.9263 (low3), 1.0875 (high3), within 0.002: a fortieth of the modes' 7-9 % offsets from 1.
K_RHO = {"nominal": 1.0067, "density_low3": 0.9263, "density_high3": 1.0875}
for c, limit in [("nominal", 310.0), ("density_low3", 300.0), ("density_high3", 320.0),
                 ("ld_plus10", 320.0), ("ld_minus10", 220.0), ("outer_on", 310.0)]:
    rows = list(csv.DictReader(open(f"{w}/{c}/fsw.csv")))
    miss = miss_of(c)
    last = rows[-1]
    print(f"{c:<14} {miss:9.1f} {float(last['pc_drange_m']):12.1f} "
          f"{float(last['pc_crange_m']):12.1f} {int(last['pc_reversals']):9d} "
          f"{float(last['pc_k_rho']):7.4f} {float(last['pc_k_ld']):6.3f}")
    check(miss <= limit, f"{c}: miss {miss:.1f} m <= {limit:.0f} m")
    # PC_TRANGE is from the last 1 Hz cycle: within the distance flown in one period
    tol = float(last["nav_velocity_mps"]) * 1.0 + 50.0
    check(abs(miss - float(last["pc_trange_m"])) < tol,
          f"{c}: FSW PC_TRANGE {float(last['pc_trange_m']):.1f} m agrees with the plant's within {tol:.0f} m")
    rate = max(abs(float(r["ctrl_bnkdot_dps"])) for r in rows)
    check(rate <= 20.0 + 1e-9, f"{c}: max |CTRL_BNKDOT| {rate:.4f} <= 20 deg/s")
    check(int(last["pc_reversals"]) >= 1, f"{c}: bank reversals commanded")
    it = max(int(r["pc_iterations"]) for r in rows)
    check(1 <= it <= 5, f"{c}: predictions per cycle {it} within 1..5")
    if c in K_RHO:
        k = float(last["pc_k_rho"])
        check(abs(k - K_RHO[c]) < 0.002, f"{c}: density estimate {k:.4f} within 0.002 of {K_RHO[c]}")
    if c.startswith("ld"):
        k = float(last["pc_k_ld"])
        want = 1.1 if c == "ld_plus10" else 0.9
        check(abs(k - want) < 0.01, f"{c}: L/D estimate {k:.4f} recovers {want}")
# segment 4 flown with the engines (human-class, target 0.3 N 22.4 E geocentric)
s = json.load(open(f"{w}/terminal/summary.json"))
tr = list(csv.DictReader(open(f"{w}/terminal/trajectory.csv")))
fr = list(csv.DictReader(open(f"{w}/terminal/fsw.csv")))
miss_t = miss_of("terminal", math.radians(0.3), math.radians(22.4))
on = [r for r in fr if int(r["pc_engine_on"]) == 1]
check(len(on) > 0 and all(int(r["pc_segment"]) == 4 for r in on), "terminal: engines on, in segment 4")
if on:
    t0 = float(on[0]["time_s"])
    prev = [r for r in fr if float(r["time_s"]) < t0]
    v0 = float(on[0]["nav_velocity_mps"])
    check(float(on[0]["pc_trange_m"]) <= 3000.0 and
          (not prev or float(prev[-1]["pc_trange_m"]) > 3000.0 - v0 * 1.1),
          f"terminal: engine start at PC_TRANGE {float(on[0]['pc_trange_m']):.1f} m <= PC_ENG_START 3000 m")
    check(all(abs(float(r["pc_throttle"]) - 0.6) < 1e-12 for r in on), "terminal: throttle PC_ENG_MULT 0.6")
burn = [r for r in tr if float(r["thrust_n"]) > 0.0]
thr = [float(r["thrust_n"]) for r in burn]
check(len(thr) > 0 and all(abs(t - 1.2e6) < 1e-6 * 1.2e6 for t in thr),
      f"terminal: plant thrust {max(thr) if thr else 0:.1f} N = 0.6 x 2 MN")
used = s["propellant_used_kg"]
flow = s["propellant_flow_integral_kg"]
lost = 62000.0 - s["final"]["mass_kg"] - s["jettisoned_kg"]
check(used > 0.0 and abs(used - flow) < 1e-6 * used and abs(lost - used) < 1e-6 * used,
      f"terminal: propellant {used:.3f} kg used, {flow:.3f} kg by T/(g0 Isp), mass lost {lost:.3f} kg")
speed = s["final"]["velocity_mps"]
check(s["stop_reason"] != "time_s" and (speed <= 20.0 + 1e-6 or s["final"]["altitude_m"] <= 1.0),
      f"terminal: stop {s['stop_reason']} at {s['final']['altitude_m']:.1f} m, {speed:.2f} m/s")
t_burn = float(burn[-1]["time_s"]) - float(burn[0]["time_s"]) if burn else 0.0
print(f"terminal: miss {miss_t:.1f} m at the stop, engines on for {t_burn:.1f} s, "
      f"{used:.1f} kg of propellant")
m_on, m_off = miss_of("outer_on"), miss_of("nominal")
print(f"outer loop: nominal miss {m_on:.1f} m with it (outer_gain 0.3), {m_off:.1f} m without "
      f"(as shipped; held-out campaigns: scripts/npc-outer-loop-heldout)")
sys.exit(1 if fails else 0)
PY
