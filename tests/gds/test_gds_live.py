#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""gds_live: edl-gds attached to a lockstep run over Cyclone DDS (docs/gds.md). The scenario is
flown twice on one domain, without, then with the bridge, two WebSocket clients and --pace 20.
Checks:
the two runs' trajectory.csv and fsw.csv are byte-identical (the bridge never publishes and
never slows the lockstep into another result); every FswTelemetry frame received over the
WebSocket equals its fsw.csv row (every column), Sensors.mass_kg equals trajectory.csv at the
same frames, and history queries give the same values; at least 90 % of the rows arrive (the
bridge reads best effort, so it may miss a sample but never alters one).
usage: test_gds_live.py BUILD_DIR SOURCE_DIR WORK_DIR DOMAIN"""
import filecmp
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gds_client as g  # noqa: E402

build, src, work, domain = sys.argv[1:5]
edl = os.path.join(build, "tools/edl/edl")
gds = os.path.join(build, "tools/edl/edl-gds")
scenario = os.path.join(src, "scenarios/mer_ballistic.yaml")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def fly(out, *extra):
    subprocess.run([edl, "run", scenario, "--domain", domain, "--out", out, "--quiet", *extra],
                   check=True, stdout=subprocess.DEVNULL)


ref, live = os.path.join(work, "without"), os.path.join(work, "with")
fly(ref)
p, base = g.start_bridge(gds, "--domain", domain)
try:
    clients = [g.Collector(base), g.Collector(base)]
    for c in clients:
        c.start()
    # paced (20x: ~2200 frames/s) so that two Python clients keep up on a loaded machine; the
    # run with the bridge and --pace must still equal the plain one byte for byte
    fly(live, "--pace", "20")
    time.sleep(1.0)
    for name in ("trajectory.csv", "fsw.csv"):
        check(filecmp.cmp(os.path.join(ref, name), os.path.join(live, name), shallow=False),
              f"{name}: the run with the bridge is byte-identical to the one without")
    st, d, _ = g.get(base, "/dictionary.json")
    tel = [(f["key"], f["fsw_csv"], 180.0 / math.pi if f.get("fsw_csv_unit") else 1.0)
           for f in d["fields"] if f.get("fsw_csv")]
    fhead, frows = g.read_csv(os.path.join(live, "fsw.csv"))
    thead, trows = g.read_csv(os.path.join(live, "trajectory.csv"))
    fcol = {c: i for i, c in enumerate(fhead)}
    by_t = {round(r[0] * 1e6): r for r in frows}
    traj_t = {round(r[0] * 1e6): r for r in trows}
    mass = thead.index("mass_kg")
    for n, c in enumerate(clients):
        fsw = [f for _, f in c.frames if f["msg"] == "fsw"]
        sens = [f for _, f in c.frames if f["msg"] == "sensors"]
        runs = {f["run"] for _, f in c.frames}
        matched = bad = 0
        for f in fsw:
            row = by_t.get(round(f["t"] * 1e6))
            if row is None:
                continue
            matched += 1
            if any(not g.close(f["values"][k] * s, row[fcol[col]]) for k, col, s in tel):
                bad += 1
        check(len(runs) == 1, f"client {n}: one run ({runs})")
        check(matched >= 0.9 * len(frows) and bad == 0,
              f"client {n}: {matched} of {len(frows)} fsw.csv rows received over the WebSocket, "
              f"{bad} differ in any of {len(tel)} columns")
        sm = [f for f in sens if round(f["t"] * 1e6) in traj_t]
        sbad = sum(not g.close(f["values"]["sensors.mass_kg"], traj_t[round(f["t"] * 1e6)][mass])
                   for f in sm)
        check(len(sm) >= 0.9 * len(trows) and sbad == 0,
              f"client {n}: Sensors.mass_kg equals trajectory.csv at {len(sm)} frames ({sbad} differ)")
    st, h, raw = g.get(base, "/history?field=fsw.nav_altitude_m&start=50&end=150")
    want = {round(r[0] * 1e6): r[fcol["nav_altitude_m"]] for r in frows if 50 <= r[0] <= 150}
    hbad = sum(not g.close(v, want.get(round(t * 1e6), math.inf)) for t, v in h["samples"])
    check(st == 200 and h["count"] >= 0.9 * len(want) and hbad == 0 and
          all(50 <= t <= 150 for t, _ in h["samples"]),
          f"history [50, 150] s of nav_altitude_m: {h['count']} of {len(want)} rows, {hbad} differ")
    st, h, _ = g.get(base, "/history?field=commands.bank_rad&start=0&end=1")
    check(st == 200 and h["count"] >= 40, f"history of commands.bank_rad: {h['count']} frames in 1 s")
    st, s, _ = g.get(base, "/status")
    check(st == 200 and s["samples"] > 0 and s["foreign_samples"] == 0, f"status: {s}")
finally:
    rc = g.stop_bridge(p)
check(rc == 0, f"edl-gds exits 0 on SIGTERM ({rc})")
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
