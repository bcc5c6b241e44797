#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Compares a target's run with the host's run of the same scenario (docs/embedded.md).

Byte-identical trajectory.csv and fsw.csv pass. Otherwise the run passes only if the caller
gave bounds (--bound METRIC=VALUE, from tests/pil/CMakeLists.txt, where each names the libm
functions responsible) and every end-of-run difference is within them; the differences, the
first differing line of each file and the bounds are printed either way. Metrics (summary.json):
altitude (final.altitude_m), speed (final.velocity_mps), miss (target.miss_distance_m) and
apoapsis (aerocapture.apoapsis_alt_m), each compared when both runs report it.
usage: compare_runs.py HOST_DIR TARGET_DIR [--bound METRIC=VALUE ...]
"""
import argparse
import json
import os
import sys

METRICS = {"altitude": ("final", "altitude_m"), "speed": ("final", "velocity_mps"),
           "miss": ("target", "miss_distance_m"), "apoapsis": ("aerocapture", "apoapsis_alt_m")}


def first_difference(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        la, lb = fa.read().split(b"\n"), fb.read().split(b"\n")
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {i + 1}: time {x.split(b',')[0].decode()} s"
    return None if len(la) == len(lb) else f"lengths differ ({len(la)} and {len(lb)} lines)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("host")
    ap.add_argument("target")
    ap.add_argument("--bound", action="append", default=[])
    args = ap.parse_args()
    bounds = {}
    for b in args.bound:
        k, _, v = b.partition("=")
        if k not in METRICS:
            sys.exit(f"compare_runs: unknown metric {k} ({', '.join(METRICS)})")
        bounds[k] = float(v)
    diffs = {f: first_difference(os.path.join(args.host, f), os.path.join(args.target, f))
             for f in ("trajectory.csv", "fsw.csv")}
    if not any(diffs.values()):
        print("compare_runs: identical to the host run (trajectory.csv, fsw.csv byte for byte)")
        return 0
    for f, d in diffs.items():
        print(f"compare_runs: {f} differs from the host run from {d}" if d else
              f"compare_runs: {f} identical")
    host = json.load(open(os.path.join(args.host, "summary.json")))
    target = json.load(open(os.path.join(args.target, "summary.json")))
    ok = host.get("stop_reason") == target.get("stop_reason")
    if not ok:
        print(f"compare_runs: stop reasons differ: {host.get('stop_reason')} on the host, "
              f"{target.get('stop_reason')} on the target")
    for name, (section, key) in METRICS.items():
        h, t = host.get(section, {}).get(key), target.get(section, {}).get(key)
        if h is None or t is None:
            continue
        d = abs(t - h)
        bound = bounds.get(name)
        verdict = ("equal" if d == 0.0 else "no bound given" if bound is None else
                   "within" if d <= bound else "OVER")
        print(f"compare_runs: {name:9} host {h!r} target {t!r} |diff| {d:.3g} "
              f"(bound {bound if bound is not None else '-'}: {verdict})")
        ok = ok and (d == 0.0 or (bound is not None and d <= bound))
    print("compare_runs: " + ("differences within the bounds" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
