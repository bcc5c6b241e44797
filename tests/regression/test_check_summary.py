#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The golden check can fail: check_summary.py on doctored summaries.

For every golden of tests/regression/ a summary is rebuilt from it (its values, its other keys
at 1.0, its events) and must pass; then copies of the MSL NPC one, each with one change, must
pass or fail as stated: a zero gone non-zero, a zero within ABS_TOL, a value off by 2e-6 and by
5e-7 relative (tolerance 1e-6), an unknown numeric key, a value and a key missing, and the
run's bookkeeping (run., lockstep.) changed or added, which is never compared.
usage: test_check_summary.py SOURCE_DIR
"""
import atexit
import copy
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile

src = sys.argv[1]
reg = os.path.join(src, "tests", "regression")
check = os.path.join(reg, "check_summary.py")
work = tempfile.mkdtemp(prefix="edl-check-summary.")
atexit.register(shutil.rmtree, work, True)
fails = []


def put(doc, path, value):
    parts = path.split(".")
    node = doc
    for part, nxt in zip(parts, parts[1:]):
        key = int(part) if isinstance(node, list) else part
        if isinstance(node, list):
            while len(node) <= key:
                node.append({})
        elif key not in node:
            node[key] = [] if nxt.isdigit() else {}
        node = node[key]
    node[int(parts[-1]) if isinstance(node, list) else parts[-1]] = value


def summary_of(golden):
    s = {"scenario": golden["scenario"], "status": golden["status"],
         "stop_reason": golden["stop_reason"], "events": [{"name": n} for n in golden["event_names"]],
         "run": {"wall_time_s": 0.1, "run_id": 7}, "lockstep": {"frames": 10}}
    for path, (value, _) in golden["values"].items():
        put(s, path, value)
    for path in golden["keys"]:
        put(s, path, 1.0)
    return s


def run(golden_path, summary, name):
    path = os.path.join(work, name + ".json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(summary, f)
    p = subprocess.run([sys.executable, check, golden_path, path], capture_output=True, text=True)
    return p.returncode, p.stdout


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        fails.append(what)


goldens = sorted(glob.glob(os.path.join(reg, "*.json")))
expect(len(goldens) >= 26, f"{len(goldens)} goldens")
for g in goldens:
    with open(g, encoding="utf-8") as f:
        golden = json.load(f)
    rc, out = run(g, summary_of(golden), "self")
    expect(rc == 0, f"{os.path.basename(g)}: its own values pass ({out.splitlines()[-1]})")

g = os.path.join(reg, "msl_npc_precision_landing.json")
with open(g, encoding="utf-8") as f:
    golden = json.load(f)
base = summary_of(golden)
expect(golden["values"]["envelope_violations"][0] == 0 and
       golden["values"]["propellant_used_kg"][0] == 0, "the MSL golden keeps its zeros")
alt = golden["values"]["final.altitude_m"][0]
cases = [  # (name, change, expected exit, text the failure line must hold)
    ("zero_to_one", lambda s: put(s, "envelope_violations", 1), 1, "envelope_violations"),
    ("zero_to_1e-6", lambda s: put(s, "propellant_used_kg", 1e-6), 1, "propellant_used_kg"),
    ("zero_within_abs_tol", lambda s: put(s, "propellant_used_kg", 5e-10), 0, ""),
    ("rel_2e-6", lambda s: put(s, "final.altitude_m", alt * (1 + 2e-6)), 1, "final.altitude_m"),
    ("rel_5e-7", lambda s: put(s, "final.altitude_m", alt * (1 + 5e-7)), 0, ""),
    ("unknown_key", lambda s: put(s, "final.new_metric_kg", 0), 1, "unknown numeric key"),
    ("unknown_section", lambda s: put(s, "aerocapture.plane_error_deg", 0.0), 1,
     "aerocapture.plane_error_deg: unknown"),
    ("missing_value", lambda s: s["final"].pop("mach"), 1, "final.mach: missing"),
    ("missing_key", lambda s: s["target"].pop("miss_distance_m"), 1,
     "target.miss_distance_m: missing"),
    ("text_key_ignored", lambda s: put(s, "message", "any text"), 0, ""),
    ("bookkeeping_ignored", lambda s: (put(s, "run.wall_time_s", 9.0),
                                       put(s, "lockstep.frame_round_trip_us.p99", 3.0)), 0, ""),
    ("stop_reason", lambda s: put(s, "stop_reason", "time_s"), 1, "FAIL stop_reason"),
]
for name, change, want, text in cases:
    s = copy.deepcopy(base)
    change(s)
    rc, out = run(g, s, name)
    expect(rc == want and text in out, f"{name}: exit {rc} (want {want}) {out.splitlines()[0]}")
sys.exit(1 if fails else 0)
