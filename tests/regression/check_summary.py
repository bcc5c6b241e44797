#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Compares a run's summary.json with a golden file (make_golden.py).

usage: check_summary.py GOLDEN.json SUMMARY.json
The golden holds exact strings ("status", "stop_reason", "event_names"); "values": a map of
dotted paths (e.g. "peak.sensed_accel_g", list elements by index: "events.0.time_s") to
[expected, relative_tolerance]; "keys": the summary's other numeric paths. A value whose
golden is 0 must be within ABS_TOL of 0; any other within max(relative_tolerance x |expected|,
ABS_TOL). Every numeric path of the summary outside IGNORED must be in "values" or "keys"
(an unknown key fails), and every path of the golden must be in the summary (a missing one
fails). Prints one line per mismatch and a closing "N passed, N failed" line; exit 1 on any.
"""
import json
import sys

# The zeros of the goldens are exact: counters (envelope violations), engines that never fire
# (propellant 0 kg), phases that start at t = 0, no plane change. A metric that becomes active
# moves them by orders of magnitude more (one violation is 1; a gram of propellant is 1e-3 kg;
# a plane error of 1e-6 deg is 0.06 m on Earth), so 1e-9 in the key's unit is as tight as can be
# asked of a double near 0 while still failing on any real change.
ABS_TOL = 1e-9

# The run's own bookkeeping, which differs between transports and runs (frame timing, wall
# time, run id, the scenario file's path and CRC): never compared, never "unknown".
IGNORED = ("lockstep.", "run.")


def numeric_paths(doc, prefix=""):
    """Every numeric leaf (not a bool) of doc as {dotted path: value}, outside IGNORED."""
    out = {}
    items = enumerate(doc) if isinstance(doc, list) else doc.items()
    for k, v in items:
        path = f"{prefix}{k}"
        if path.startswith(IGNORED) or (path + ".").startswith(IGNORED):
            continue
        if isinstance(v, (dict, list)):
            out.update(numeric_paths(v, path + "."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[path] = v
    return out


def compare(golden, summary):
    """(passed, list of failure lines)."""
    passed, fails = 0, []
    for key in ("status", "stop_reason"):
        if summary.get(key) == golden[key]:
            passed += 1
        else:
            fails.append(f"FAIL {key}: {summary.get(key)!r}, golden {golden[key]!r}")
    names = [e["name"] for e in summary.get("events", [])]
    if names == golden["event_names"]:
        passed += 1
    else:
        fails.append(f"FAIL events: {names}, golden {golden['event_names']}")
    found = numeric_paths(summary)
    for path, (expected, rel_tol) in golden["values"].items():
        if path not in found:
            fails.append(f"FAIL {path}: missing")
            continue
        got = found[path]
        tol = ABS_TOL if expected == 0 else max(rel_tol * abs(expected), ABS_TOL)
        if abs(got - expected) <= tol:
            passed += 1
        else:
            fails.append(f"FAIL {path}: {got!r}, golden {expected!r} (tolerance {tol:g})")
    for path in golden.get("keys", []):
        if path in found:
            passed += 1
        else:
            fails.append(f"FAIL {path}: missing")
    known = set(golden["values"]) | set(golden.get("keys", []))
    for path in sorted(set(found) - known):
        fails.append(f"FAIL {path}: unknown numeric key {found[path]!r} (not in the golden)")
    return passed, fails


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        golden = json.load(f)
    with open(sys.argv[2], encoding="utf-8") as f:
        summary = json.load(f)
    passed, fails = compare(golden, summary)
    for line in fails:
        print(line)
    print(f"{passed} passed, {len(fails)} failed")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
