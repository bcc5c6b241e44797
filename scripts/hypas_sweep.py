#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Aerocapture corridor and robustness sweep for a HYPAS scenario (issue 9).

Flies copies of a scenario with `edl run --transport inproc` and prints one table row per case:
outcome (captured / escape / impact / in_atmosphere), exit apoapsis altitude and its error
against the scenario's target, plane error and the correction dV of summary.json, then a
summary (fraction captured, fraction within the dV budget, apoapsis error spread).

  --corridor     first computes, for each atmosphere mode, the theoretical entry corridor
                 of the same vehicle in that atmosphere: the steepest flight-path angle at
                 which full lift up (constant bank 0) still leaves the atmosphere with an
                 apoapsis at or above the target, and the shallowest at which full lift
                 down (bank 180) still captures with an apoapsis at or below it (bisection
                 to --tol-deg); the guided cases of that mode are then spread over its
                 corridor (--points, ends included) instead of --fpa-deg.
  --fpa-deg      entry flight-path angles (comma list; default: the scenario's)
  --atmos        atmosphere perturbation modes (mean, low1, high1, low3, high3, perturbed...)
  --ld-offsets   L/D offsets added to the plant's C_L/C_D (guidance keeps its own L/D)
  --seeds        perturbation seeds (matter for the perturbed modes)
  --apo-tol-pct  the summary also counts the captured cases within this apoapsis error (5 %)
Exit status: 0, or 1 when a run fails to produce a summary. Needs PyYAML.
"""
import argparse
import copy
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import yaml


def floats(text):
    return [float(x) for x in text.split(",") if x.strip() != ""]


def run_case(edl, base, workdir, name, fpa, mode, ld_off, seed, bank=None):
    scn = copy.deepcopy(base)
    scn["scenario"] = name
    scn["initial"]["fpa_deg"] = fpa
    atm = scn["atmosphere"]
    if mode != "mean":
        atm["perturbation"] = {"mode": mode, "seed": seed}
    aero = scn["vehicle"]["aero"]
    aero["cl"] = aero["cd"] * (aero["cl"] / aero["cd"] + ld_off)
    if bank is not None:  # corridor bound: open loop at constant bank, perfect controller
        scn["fsw"]["guidance"] = {"mode": "constant_bank", "bank_deg": bank}
        scn["fsw"]["controller"] = {"mode": "perfect"}
    path = os.path.join(workdir, name + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scn, f, sort_keys=False)
    out = os.path.join(workdir, name)
    subprocess.run([edl, "run", path, "--transport", "inproc", "--out", out, "--quiet"],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    try:
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def outcome(summary):
    if summary is None:
        return "failed", None
    orbit = summary.get("orbit")
    if orbit is not None:
        apo = orbit.get("apoapsis_alt_m")
        return ("captured", apo) if apo is not None else ("escape", None)
    if summary.get("stop_reason") == "altitude_m":
        return "impact", None
    return "in_atmosphere", None


def bisect(ok, good, bad, tol):
    """Last angle for which ok() holds between good (holds) and bad (does not)."""
    while abs(good - bad) > tol:
        mid = 0.5 * (good + bad)
        if ok(mid):
            good = mid
        else:
            bad = mid
    return good


def corridor(edl, base, workdir, target_apo, tol, fpa0, mode, seed):
    count = [0]

    def flown(fpa, bank):
        count[0] += 1
        name = "corr_%s_%d_%d" % (mode, seed, count[0])
        s = run_case(edl, base, workdir, name, fpa, mode, 0.0, seed, bank)
        return outcome(s)

    def lift_up_ok(fpa):  # exits with enough energy
        kind, apo = flown(fpa, 0.0)
        return kind == "escape" or (kind == "captured" and apo >= target_apo)

    def lift_down_ok(fpa):  # still captured to at most the target apoapsis
        kind, apo = flown(fpa, 180.0)
        return kind in ("impact", "in_atmosphere") or (kind == "captured" and apo <= target_apo)

    steep = bisect(lift_up_ok, fpa0 + 3.0, fpa0 - 10.0, tol) if lift_up_ok(fpa0 + 3.0) else None
    shallow = bisect(lift_down_ok, fpa0 - 3.0, fpa0 + 5.0, tol) if lift_down_ok(fpa0 - 3.0) else None
    return steep, shallow


def fmt_deg(x):
    return "-" if x is None else "%.3f" % x


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("scenario")
    p.add_argument("--edl", default=os.environ.get("EDL", "edl"))
    p.add_argument("--fpa-deg", type=floats)
    p.add_argument("--corridor", action="store_true")
    p.add_argument("--points", type=int, default=5)
    p.add_argument("--tol-deg", type=float, default=0.05)
    p.add_argument("--atmos", default="mean,low1,high1,low3,high3")
    p.add_argument("--ld-offsets", type=floats, default=[0.0])
    p.add_argument("--seeds", default="1")
    p.add_argument("--dv-budget-mps", type=float, default=90.0)
    p.add_argument("--apo-tol-pct", type=float, default=5.0)
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    with open(a.scenario) as f:
        base = yaml.safe_load(f)
    hp = base["fsw"]["guidance"].get("hypas")
    if hp is None:
        sys.exit("%s: fsw.guidance.mode is not hypas" % a.scenario)
    target = hp["target"]["apoapsis_alt_m"]
    fpa0 = float(base["initial"]["fpa_deg"])
    with tempfile.TemporaryDirectory(prefix="hypas_sweep_") as work:
        modes, seeds = a.atmos.split(","), [int(x) for x in a.seeds.split(",")]
        fpas = {(m, sd): a.fpa_deg or [fpa0] for m in modes for sd in seeds}
        if a.corridor:
            def one(key):
                return key, corridor(a.edl, base, work, target, a.tol_deg, fpa0, *key)
            with ThreadPoolExecutor(max_workers=a.jobs) as pool:
                bounds = list(pool.map(one, list(fpas)))
            n = max(a.points, 2)
            for (m, sd), (steep, shallow) in bounds:
                print("corridor (full lift up / full lift down), atmosphere %s seed %d: steep %s "
                      "deg, shallow %s deg" % (m, sd, fmt_deg(steep), fmt_deg(shallow)))
                if steep is None or shallow is None or steep > shallow:
                    sys.exit("no entry corridor found around %.2f deg" % fpa0)
                fpas[(m, sd)] = [steep + (shallow - steep) * i / (n - 1) for i in range(n)]
        cases = [(f, m, l, sd) for (m, sd) in fpas for f in fpas[(m, sd)] for l in a.ld_offsets]
        cases.sort(key=lambda c: (modes.index(c[1]), c[3], c[2], c[0]))
        with ThreadPoolExecutor(max_workers=a.jobs) as pool:
            sums = list(pool.map(lambda c: run_case(a.edl, base, work, "case%d" % c[0], *c[1]),
                                 enumerate(cases)))
    print("%9s %-10s %7s %5s %-13s %12s %9s %9s %9s" % ("fpa_deg", "atmos", "ld_off", "seed",
          "outcome", "apoapsis_km", "error_%", "plane_deg", "dv_mps"))
    counts, within, near, errors, failed = {}, 0, 0, [], False
    for (f, m, l, s), sm in zip(cases, sums):
        kind, apo = outcome(sm)
        failed |= kind == "failed"
        counts[kind] = counts.get(kind, 0) + 1
        ac = (sm or {}).get("aerocapture", {})
        err, dv, plane = ac.get("apoapsis_error_pct"), ac.get("dv_total_mps"), ac.get("plane_error_deg")
        if dv is not None and dv <= a.dv_budget_mps:
            within += 1
        if err is not None:
            errors.append(err)
            near += abs(err) <= a.apo_tol_pct
        fmt = lambda v, spec: spec % v if v is not None else "-"
        print("%9.3f %-10s %7.3f %5d %-13s %12s %9s %9s %9s" % (f, m, l, s, kind,
              fmt(apo and apo / 1e3, "%.1f"), fmt(err, "%.2f"), fmt(plane, "%.3f"), fmt(dv, "%.1f")))
    n = len(cases)
    print("cases %d: %s" % (n, ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    print("captured %.2f %%, within %.0f m/s dV %.2f %%" % (100.0 * counts.get("captured", 0) / n,
          a.dv_budget_mps, 100.0 * within / n))
    print("within %g %% of the target apoapsis %.2f %%" % (a.apo_tol_pct, 100.0 * near / n))
    if errors:
        errors.sort()
        print("apoapsis error %%: min %.2f, median %.2f, max %.2f" % (errors[0],
              errors[len(errors) // 2], errors[-1]))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
