#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""HTML report of an EDL-HIL Monte Carlo campaign (`edl mc`; docs/reports.md).

usage: /usr/bin/python3 tools/plot/mc_report.py CAMPAIGN_DIR
Reads CAMPAIGN_DIR/{manifest.json, trials.csv, traj.bin, campaign.json} and writes
CAMPAIGN_DIR/report/*.png and CAMPAIGN_DIR/report.html (self-contained: the figures are
embedded). The page has the campaign header, the dispersed inputs, the success criteria with
their Clopper-Pearson intervals, histograms of the metrics that vary (p1/p50/p99 marked), the
landing footprint with its ellipses or the aerocapture apoapsis-periapsis scatter when the
columns are there, the altitude-velocity and g-load envelopes of all trials, and the failed
and error trials. Statistics are campaign.json's (completed trials for the metrics, as there);
the figures are drawn from trials.csv and traj.bin.
Exit status: 0, or 2 on bad input (the file is named).
"""
import csv
import fnmatch
import os
import struct
import sys

import numpy as np

import edl_html
import edl_plots
from edl_plots import axis_label, dig, fmt, plt

LEAD_COLUMNS = ("index", "seed", "status", "stop_reason")
TRAJ_MAGIC = b"EDLT"
TRAJ_FIELDS = ("time_s", "altitude_m", "velocity_mps", "sensed_accel_g")
# Histograms drawn when the campaign has the metric and it varies, in this order (shell
# patterns over the metric names); at most MAX_HISTOGRAMS.
DEFAULT_METRICS = ["peak.sensed_accel_g", "peak.heat_rate_wm2", "peak.dynamic_pressure_pa",
                   "peak.heat_load_jm2", "final.altitude_m", "final.velocity_mps", "final.mach",
                   "target.miss_distance_m", "touchdown.speed_mps", "propellant_used_kg",
                   "aerocapture.dv_total_mps", "aerocapture.apoapsis_error_m",
                   "aerocapture.plane_error_deg", "orbit.apoapsis_alt_m", "orbit.periapsis_alt_m",
                   "events.*.altitude_m", "events.*.mach"]
MAX_HISTOGRAMS = 18
# summary.json stop_reason -> the quantity it stops on (docs/outputs.md#summaryjson)
STOP_QUANTITY = {"altitude_m": "altitude_m", "exit_altitude_m": "altitude_m",
                 "mach_below": "mach", "velocity_below_mps": "velocity_mps", "time_s": "time_s"}
STATUS_STYLE = {"completed": ("tab:blue", 0.35), "failed": ("tab:red", 0.8),
                "error": ("tab:orange", 0.8)}


# ---------------------------------------------------------------------------------------
# reading


def read_trials(path):
    """(header, rows): trials.csv as a list of column names and of dicts name -> text."""
    try:
        with open(edl_plots.require_file(path), newline="", encoding="utf-8") as f:
            table = list(csv.reader(f))
    except (OSError, csv.Error, UnicodeDecodeError) as e:
        edl_plots.die(f"{path}: {e}")
    if not table or any(c not in table[0] for c in LEAD_COLUMNS):
        edl_plots.die(f"{path}: no header with {', '.join(LEAD_COLUMNS)}")
    header = table[0]
    for line, row in enumerate(table[1:], start=2):
        if len(row) != len(header):
            edl_plots.die(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
    return header, [dict(zip(header, row)) for row in table[1:]]


def number(text):
    """A trials.csv number, NaN when empty or not a number (a text metric)."""
    try:
        return float(text)
    except ValueError:
        return float("nan")


def read_traj(path):
    """traj.bin: (points per trial, [(index, {field: float array of the n points used})] in
    file order)."""
    try:
        with open(edl_plots.require_file(path), "rb") as f:
            blob = f.read()
    except OSError as e:
        edl_plots.die(f"{path}: {e}")
    if len(blob) < 16 or blob[:4] != TRAJ_MAGIC:
        edl_plots.die(f"{path}: not a traj.bin file (no EDLT header)")
    version, points, fields = struct.unpack_from("<3I", blob, 4)
    if version != 1 or fields != len(TRAJ_FIELDS):
        edl_plots.die(f"{path}: version {version} with {fields} fields; this script reads "
                      f"version 1 with {len(TRAJ_FIELDS)}")
    size = 8 + 4 * points * fields
    if (len(blob) - 16) % size:
        edl_plots.die(f"{path}: {len(blob) - 16} bytes of records is not a whole number of "
                      f"{size}-byte records")
    records = []
    for off in range(16, len(blob), size):
        index, n = struct.unpack_from("<2I", blob, off)
        arrays = np.frombuffer(blob, "<f4", points * fields, off + 8).reshape(fields, points)
        records.append((index, {k: arrays[i, :min(n, points)].astype(float)
                                for i, k in enumerate(TRAJ_FIELDS)}))
    return points, records


def load_campaign(cdir):
    manifest = edl_plots.read_json(os.path.join(cdir, "manifest.json"))
    campaign = edl_plots.read_json(os.path.join(cdir, "campaign.json"))
    trials_path = os.path.join(cdir, "trials.csv")
    header, rows = read_trials(trials_path)
    expected = str(manifest.get("header", "")).strip()
    if expected and expected.split(",") != header:
        edl_plots.die(f"{trials_path}: header differs from manifest.json's (files of two "
                      "campaigns?)")
    inputs = [n for n in (campaign.get("inputs") or {}) if n in header]
    skip = set(LEAD_COLUMNS) | set(inputs) | {"message"}
    metrics = [n for n in header if n not in skip]
    points, traj = read_traj(os.path.join(cdir, "traj.bin"))
    return {"dir": cdir, "manifest": manifest, "campaign": campaign, "header": header,
            "rows": rows, "inputs": inputs, "metrics": metrics, "traj": traj,
            "traj_points": points}


def values(c, name, completed_only=True):
    """The column as floats (NaN where empty or text), completed trials only by default."""
    return np.array([number(r[name]) for r in c["rows"]
                     if not completed_only or r["status"] == "completed"], dtype=float)


def has_columns(c, *names):
    return all(n in c["header"] for n in names)


# ---------------------------------------------------------------------------------------
# figures


def stop_metrics(c):
    """The metrics that are the stop condition's own value when every completed trial stopped
    on one condition (final.altitude_m of a stop at stop.altitude_m: not an outcome)."""
    reasons = {r["stop_reason"] for r in c["rows"] if r["status"] == "completed"}
    if len(reasons) != 1:
        return set()
    reason = reasons.pop()
    q = STOP_QUANTITY.get(reason)
    return {f"final.{q}", f"events.{reason}.{q}"} if q else set()


def is_trigger_value(v):
    """An event's field that spreads over less than 0.1 % of its magnitude is the value the
    event fires on (events.mach_5.mach ~ 5), not an outcome."""
    v = edl_plots.finite(v)
    return float(np.ptp(v)) < 1e-3 * float(np.max(np.abs(v)))


def pick_metrics(c):
    """The DEFAULT_METRICS the campaign has, varying over completed trials, without the stop
    condition's value and without a column identical to one already picked (the stop event
    repeats final.*)."""
    picked, seen, skip = [], [], stop_metrics(c)
    for pattern in DEFAULT_METRICS:
        for name in fnmatch.filter(c["metrics"], pattern):
            v = values(c, name)
            if name in picked or name in skip or not edl_plots.is_varying(v) or \
                    (name.startswith("events.") and is_trigger_value(v)):
                continue
            if any(np.array_equal(v, s, equal_nan=True) for s in seen):
                continue
            picked.append(name)
            seen.append(v)
    return picked[:MAX_HISTOGRAMS]


def percentile_marks(c, name, v):
    """[(label, value)] of p1, p50, p99: campaign.json's, else computed from v."""
    stats = dig(c["campaign"], "metrics", name) or {}
    marks = []
    for key, q in (("p1", 1), ("p50", 50), ("p99", 99)):
        value = stats.get(key)
        marks.append((key, float(value) if value is not None
                      else float(np.percentile(edl_plots.finite(v), q))))
    return marks


def fig_histogram(c, name, out):
    v = edl_plots.finite(values(c, name))
    scale, unit = edl_plots.scaled_unit(name, v)
    fig, ax = plt.subplots(figsize=(4.6, 3.3))
    bins = int(np.clip(np.sqrt(v.size) * 2, 5, 40))
    ax.hist(v * scale, bins=bins, color="tab:blue", alpha=0.7)
    ax.ticklabel_format(axis="x", useOffset=False)
    for (label, x), style in zip(percentile_marks(c, name, v), (":", "-", "--")):
        ax.axvline(x * scale, color="k", ls=style, lw=1.1, label=f"{label} {x * scale:.4g}")
    ax.set_xlabel(axis_label(edl_plots.quantity(name), unit))
    ax.set_ylabel("trials")
    ax.set_title(name, fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    png = os.path.join(out, "hist_" + name.replace(".", "_") + ".png")
    return edl_plots.save(fig, png), f"{name}: {v.size} completed trials"


def ellipse_xy(centre, e):
    """Points of a footprint ellipse {semi_major_m, semi_minor_m, orientation_deg} about
    centre (x downrange, y crossrange; orientation from x towards y)."""
    th = np.linspace(0, 2 * np.pi, 181)
    phi = np.radians(e["orientation_deg"])
    a, b = e["semi_major_m"], e["semi_minor_m"]
    x = centre[0] + a * np.cos(th) * np.cos(phi) - b * np.sin(th) * np.sin(phi)
    y = centre[1] + a * np.cos(th) * np.sin(phi) + b * np.sin(th) * np.cos(phi)
    return x, y


def fig_footprint(c, out):
    fp = dig(c["campaign"], "footprint")
    if not has_columns(c, "target.downrange_error_m", "target.crossrange_error_m"):
        return None
    x, y = values(c, "target.downrange_error_m"), values(c, "target.crossrange_error_m")
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if x.size == 0:
        return None
    extent = max(np.max(np.abs(np.concatenate([x, y]))), 1.0)
    ellipses = [(k, lab, st) for k, lab, st in (("ellipse_3sigma", "3σ ellipse", "-"),
                                                 ("ellipse_99", "99 % ellipse", "--"))
                if fp and dig(fp, k, "semi_major_m") is not None]
    if ellipses:
        extent = max(extent, max(abs(fp["mean_downrange_m"]) + fp[k]["semi_major_m"]
                                 for k, _, _ in ellipses))
    scale, unit = (1e-3, "km") if extent > 5e3 else (1.0, "m")
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    ax.scatter(x * scale, y * scale, s=14, alpha=0.7, label=f"trials ({x.size} completed)")
    ax.plot([0], [0], "k+", ms=14, mew=2, label="target")
    if fp and "mean_downrange_m" in fp:
        centre = (fp["mean_downrange_m"], fp["mean_crossrange_m"])
        ax.plot([centre[0] * scale], [centre[1] * scale], "rx", ms=8, label="mean")
        for key, label, style in ellipses:
            ex, ey = ellipse_xy(centre, fp[key])
            p = fp[key].get("probability")
            ax.plot(ex * scale, ey * scale, "r" + style, lw=1.2,
                    label=f"{label} (P = {fmt(p, 3)})" if p is not None else label)
    ax.set_xlabel(axis_label("downrange error (+ long)", unit))
    ax.set_ylabel(axis_label("crossrange error (+ right of the track)", unit))
    ax.set_title("landing footprint, track frame")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    caption = ("Miss in the track frame (target.downrange_error_m, target.crossrange_error_m "
               "of trials.csv); ellipses centred on the mean, from campaign.json footprint.")
    return edl_plots.save(fig, os.path.join(out, "footprint.png")), caption


def fig_aerocapture(c, out):
    if not has_columns(c, "orbit.apoapsis_alt_m", "orbit.periapsis_alt_m"):
        return None
    apo, peri = values(c, "orbit.apoapsis_alt_m"), values(c, "orbit.periapsis_alt_m")
    if not (np.isfinite(apo) & np.isfinite(peri)).any():
        return None
    outcome = [r.get("aerocapture.outcome", "") for r in c["rows"] if r["status"] == "completed"]
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    for word in sorted(set(outcome)):
        sel = np.array([o == word for o in outcome]) & np.isfinite(apo) & np.isfinite(peri)
        if sel.any():
            ax.scatter(peri[sel] / 1e3, apo[sel] / 1e3, s=14, alpha=0.7,
                       label=f"{word or 'no outcome'} ({int(sel.sum())})")
    if has_columns(c, "aerocapture.target_apoapsis_alt_m"):
        for target in np.unique(edl_plots.finite(values(c, "aerocapture.target_apoapsis_alt_m"))):
            ax.axhline(target / 1e3, color="k", ls="--", lw=1.0,
                       label=f"target apoapsis {target / 1e3:.4g} km")
    ax.set_xlabel(axis_label("periapsis altitude", "km"))
    ax.set_ylabel(axis_label("apoapsis altitude", "km"))
    ax.set_title("orbit after the pass")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    hyperbolic = int(np.sum(~np.isfinite(apo)))
    caption = ("Apoapsis vs periapsis altitude of the completed trials after atmospheric exit "
               f"(orbit.* of trials.csv); {hyperbolic} without an apoapsis (hyperbolic or no "
               "exit) not drawn.")
    return edl_plots.save(fig, os.path.join(out, "aerocapture.png")), caption


def envelope(curves, grid):
    """(lo, hi) over grid of the union of polylines [(x, y)]: at each grid value the least and
    greatest y of every segment that spans it (x need not be monotonic); NaN where none."""
    lo = np.full(grid.size, np.inf)
    hi = np.full(grid.size, -np.inf)
    g = grid[:, None]
    for x, y in curves:
        if x.size < 2:
            continue
        x0, x1, y0, y1 = x[:-1], x[1:], y[:-1], y[1:]
        spans = (g >= np.minimum(x0, x1)) & (g <= np.maximum(x0, x1))
        dx = np.where(x1 != x0, x1 - x0, 1.0)
        yi = np.where(x1 != x0, y0 + (g - x0) * (y1 - y0) / dx, y0)
        lo = np.minimum(lo, np.where(spans, yi, np.inf).min(axis=1))
        hi = np.maximum(hi, np.where(spans, yi, -np.inf).max(axis=1))
    bad = ~np.isfinite(lo)
    lo[bad], hi[bad] = np.nan, np.nan
    return lo, hi


def trial_status(c):
    return {int(r["index"]): r["status"] for r in c["rows"]}


def draw_envelope(ax, c, xkey, ykey, xscale, yscale):
    """All trials of traj.bin as thin translucent lines (coloured by status) and the min-max
    band over them."""
    status = trial_status(c)
    curves, labelled = [], set()
    for index, rec in c["traj"]:
        x, y = rec[xkey] * xscale, rec[ykey] * yscale
        ok = np.isfinite(x) & np.isfinite(y)
        if ok.sum() < 2:
            continue
        st = status.get(index, "completed")
        colour, alpha = STATUS_STYLE.get(st, ("tab:gray", 0.5))
        ax.plot(x[ok], y[ok], color=colour, alpha=alpha, lw=0.7,
                label=st if st not in labelled else None)
        labelled.add(st)
        curves.append((x[ok], y[ok]))
    if not curves:
        return 0
    allx = np.concatenate([x for x, _ in curves])
    grid = np.linspace(allx.min(), allx.max(), 400)
    lo, hi = envelope(curves, grid)
    ax.fill_between(grid, lo, hi, color="k", alpha=0.12, lw=0, label="min–max band",
                    zorder=1)
    ax.plot(grid, lo, "k-", grid, hi, "k-", lw=0.6, zorder=3)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return len(curves)


def fig_envelopes(c, out):
    figs = []
    for name, xkey, ykey, xs, ys, xlabel, ylabel, title in (
            ("envelope_alt_vel.png", "velocity_mps", "altitude_m", 1e-3, 1e-3,
             axis_label("planet-relative velocity", "km/s"), axis_label("altitude", "km"),
             "altitude vs velocity, all trials"),
            ("envelope_g_load.png", "time_s", "sensed_accel_g", 1.0, 1.0,
             axis_label("time", "s"), axis_label("sensed acceleration", "g₀"),
             "g-load vs time, all trials")):
        fig, ax = plt.subplots(figsize=(5.6, 4.2))
        n = draw_envelope(ax, c, xkey, ykey, xs, ys)
        if n == 0:
            plt.close(fig)
            continue
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        fig.tight_layout()
        figs.append((edl_plots.save(fig, os.path.join(out, name)),
                     f"{n} trials from traj.bin (at most {c['traj_points']} points each); "
                     "grey band: least to greatest over the trials."))
    return figs


# ---------------------------------------------------------------------------------------
# tables


def header_rows(c):
    camp, m = c["campaign"], c["manifest"]
    t = camp.get("trials") or {}
    counts = (f"{t.get('total', '–')} total: {t.get('completed', '–')} completed, "
              f"{t.get('failed', '–')} failed, {t.get('error', '–')} error")
    return [("scenario", dig(camp, "campaign", "scenario") or m.get("scenario", "–")),
            ("dispersions", dig(camp, "campaign", "dispersions") or m.get("dispersions", "–")),
            ("seed", dig(camp, "campaign", "seed") if dig(camp, "campaign", "seed") is not None
             else m.get("seed", "–")),
            ("trials", counts),
            ("config hash", dig(camp, "campaign", "config_hash") or m.get("config_hash", "–")),
            ("edl version", m.get("version", "–")),
            ("trials in traj.bin", len(c["traj"]))]


def stats_rows(stats, names):
    rows = []
    for name in names:
        s = stats.get(name) or {}
        if "counts" in s:
            continue
        rows.append((name, edl_plots.unit_of(name) or "–", fmt(s.get("n")), fmt(s.get("mean"), 6),
                     fmt(s.get("std"), 4), fmt(s.get("min"), 6), fmt(s.get("max"), 6),
                     fmt(s.get("p1"), 6), fmt(s.get("p50"), 6), fmt(s.get("p99"), 6)))
    return rows


STATS_HEADERS = ("name", "unit", "n", "mean", "std", "min", "max", "p1", "p50", "p99")


def success_rows(c):
    rows = []
    for s in c["campaign"].get("success") or []:
        ci = s.get("ci95") or [None, None]
        rows.append((s.get("criterion", "?"),
                     f"{s.get('successes', '–')}/{s.get('trials', '–')}",
                     fmt(s.get("fraction")), f"[{fmt(ci[0])}, {fmt(ci[1])}]"))
    return rows


def counts_rows(stats):
    """(name, value, trials) of the text inputs or metrics ({"counts": {value: n}})."""
    return [(name, word, n) for name, s in stats.items() if isinstance(s, dict)
            for word, n in (s.get("counts") or {}).items()]


def counts_table(stats, what):
    rows = counts_rows(stats)
    return edl_html.table((what, "value", "trials"), rows, (0, 1)) if rows else ""


def aerocapture_rows(c):
    a = dig(c["campaign"], "aerocapture")
    if not a:
        return []
    def ci(key):
        v = a.get(key) or [None, None]
        return f"[{fmt(v[0])}, {fmt(v[1])}]"
    rows = [("captured", f"{a.get('captured', '–')}/{a.get('trials', '–')}",
             fmt(a.get("capture_fraction")), ci("capture_ci95"))]
    if a.get("dv_budget_mps") is not None:
        rows.append((f"ΔV ≤ {fmt(a['dv_budget_mps'])} m/s",
                     f"{a.get('within_budget', '–')}/{a.get('trials', '–')}",
                     fmt(a.get("dv_budget_fraction")), ci("dv_budget_ci95")))
    return rows


def footprint_rows(c):
    fp = dig(c["campaign"], "footprint")
    if not fp:
        return []
    rows = [("mean downrange / crossrange [m]",
             f"{fmt(fp.get('mean_downrange_m'), 5)} / {fmt(fp.get('mean_crossrange_m'), 5)}"),
            ("std downrange / crossrange [m]",
             f"{fmt(fp.get('std_downrange_m'), 5)} / {fmt(fp.get('std_crossrange_m'), 5)}"),
            ("correlation", fmt(fp.get("correlation")))]
    for key, label in (("ellipse_3sigma", "3σ"), ("ellipse_99", "99 %")):
        e = fp.get(key)
        if e:
            rows.append((f"{label} ellipse: semi-axes [m], orientation [deg], P",
                         f"{fmt(e.get('semi_major_m'), 5)} × {fmt(e.get('semi_minor_m'), 5)}, "
                         f"{fmt(e.get('orientation_deg'), 4)}, {fmt(e.get('probability'), 4)}"))
    return rows


def failure_rows(c):
    return [(r["index"], r["status"], r["stop_reason"], r.get("message", ""))
            for r in c["rows"] if r["status"] != "completed"]


# ---------------------------------------------------------------------------------------


def figures_html(figs):
    return "".join(edl_html.figure(png, cap) for png, cap in figs)


def main():
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        sys.stderr.write(__doc__)
        sys.exit(2)
    c = load_campaign(sys.argv[1])
    out = os.path.join(c["dir"], "report")
    os.makedirs(out, exist_ok=True)
    camp = c["campaign"]
    metrics = pick_metrics(c)
    hists = [fig_histogram(c, name, out) for name in metrics]
    footprint = fig_footprint(c, out)
    aerocapture = fig_aerocapture(c, out)
    envelopes = fig_envelopes(c, out)
    failures = failure_rows(c)
    E = edl_html
    sections = [
        E.section("Campaign", E.table(("item", "value"), header_rows(c), (0, 1))),
        E.section("Dispersed inputs (campaign.json inputs, all trials)",
                  E.table(STATS_HEADERS, stats_rows(camp.get("inputs") or {}, c["inputs"]),
                          (0, 1)),
                  counts_table(camp.get("inputs") or {}, "text input")),
        E.section("Success criteria (Clopper–Pearson 95 % intervals)",
                  E.table(("criterion", "successes/trials", "fraction", "95 % interval"),
                          success_rows(c), (0,)) if camp.get("success") else
                  E.note("The dispersion file states no success criteria.")),
        E.section("Metrics (completed trials)",
                  E.note("Histograms of the metrics that vary; dotted p1, solid p50, dashed "
                         "p99 (campaign.json)." if metrics else "No default metric varies."),
                  E.table(STATS_HEADERS, stats_rows(camp.get("metrics") or {}, metrics), (0, 1)),
                  figures_html(hists), counts_table(camp.get("metrics") or {}, "text metric")),
        E.section("Landing footprint", figures_html([footprint]),
                  E.table(("item", "value"), footprint_rows(c), (0,))) if footprint else "",
        E.section("Aerocapture", figures_html([aerocapture]),
                  E.table(("", "trials", "fraction", "95 % interval"), aerocapture_rows(c), (0,))
                  if aerocapture_rows(c) else "") if aerocapture else "",
        E.section("Envelopes (traj.bin)", figures_html(envelopes)) if envelopes else "",
        E.section(f"Failed and error trials ({len(failures)})",
                  E.table(("index", "status", "stop reason", "message"), failures, (1, 2, 3))
                  if failures else E.note("None: every trial completed."))]
    page = os.path.join(c["dir"], "report.html")
    scenario = dig(camp, "campaign", "scenario") or c["manifest"].get("scenario", "?")
    n = E.write_page(page, f"EDL-HIL Monte Carlo report: {os.path.basename(str(scenario))}",
                     f"From {os.path.abspath(c['dir'])}: manifest.json, trials.csv, traj.bin, "
                     "campaign.json.", sections)
    print(f"mc_report: {page} ({n} figures)")


if __name__ == "__main__":
    main()
