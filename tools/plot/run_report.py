#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""HTML report of one EDL-HIL run (docs/reports.md).

usage: /usr/bin/python3 tools/plot/run_report.py RUN_DIR
Reads RUN_DIR/{trajectory.csv, fsw.csv, summary.json} (docs/outputs.md) and writes
RUN_DIR/report/*.png and RUN_DIR/report.html (self-contained: the figures are embedded).
Figures: the four trajectory panels of plot_run.py; bank command and bank angle with the
reversals; throttle, thrust and mass when engines fire; the panel of the guidance mode flown
(theoretical, NPC or HYPAS, found from its non-zero fsw.csv columns). The guidance phases
(fsw.csv `phase`) are shaded on the time axes. A figure that does not apply is left out.
Exit status: 0, or 2 on bad input (the file is named).
"""
import os
import re
import sys

import numpy as np

import edl_html
import edl_plots
from edl_plots import axis_label, plt

# HYPAS HP_AC_PHASE codes (docs/guidance/hypas.md#telemetry)
HYPAS_PHASES = {0: "HYPAS entry", 1: "HYPAS capture", 2: "HYPAS exit"}
HYPAS_COLOURS = {0: "#eeeeee", 1: "#fce5cd", 2: "#d9ead3"}
FSW_PALETTE = (edl_plots.PHASE_NAMES, edl_plots.PHASE_COLOURS)  # names, colours of the codes
HYPAS_PALETTE = (HYPAS_PHASES, HYPAS_COLOURS)
# A guidance mode is flown when one of its telemetry columns is non-zero (docs/outputs.md:
# the columns of a mode that is not flown are 0).
MODE_PREFIXES = {"theoretical": "th_", "npc": "pc_", "hypas": "hp_"}
HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def column(data, name):
    """The column, or None when the file does not have it."""
    return data[name] if name in data.dtype.names else None


def any_nonzero(data, *names):
    """True when one of the named columns exists and has a non-zero entry."""
    cols = [column(data, n) for n in names]
    return any(c is not None and bool(np.any(c != 0)) for c in cols)


def modes_flown(fsw):
    """The guidance modes with telemetry: those with a non-zero column of their prefix."""
    return [mode for mode, prefix in MODE_PREFIXES.items()
            if any_nonzero(fsw, *[n for n in fsw.dtype.names if n.startswith(prefix)])]


def bank_command(fsw):
    """(column name, values) of the bank command: the guidance's, else the controller's."""
    for name in ("guidance_bank_cmd_deg", "ctrl_bnkcmd_deg"):
        if any_nonzero(fsw, name):
            return name, fsw[name]
    return None, None


def sign_changes(time_s, values):
    """Times where the sign of values changes (zeros carry the previous sign)."""
    times, last = [], 0.0
    for t, v in zip(time_s, values):
        s = float(np.sign(v))
        if s != 0.0 and last != 0.0 and s != last:
            times.append(float(t))
        last = s if s != 0.0 else last
    return times


def fsw_phase_spans(fsw):
    """Spans of the sequencer phases, or [] when only one phase is flown (nothing to shade)."""
    phase = column(fsw, "phase")
    if phase is None or len(np.unique(phase)) < 2:
        return []
    return edl_plots.phase_spans(fsw["time_s"], phase)


def shade(ax, spans, palette=FSW_PALETTE):
    """Shades phase spans on a time axis (the sequencer's phases unless told)."""
    edl_plots.shade_spans(ax, spans, palette[1])


def panel_figure(title, panels, ncols=2, size=(11, 3.6), spans=(), palette=FSW_PALETTE):
    """A figure with one axis per panel function draw(ax), in rows of ncols, and the legend
    of the phases shaded (spans) below them."""
    nrows = (len(panels) + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(size[0], size[1] * nrows), squeeze=False)
    flat = axes.ravel()
    for ax, draw in zip(flat, panels):
        draw(ax)
        ax.grid(True, alpha=0.3)
    for ax in flat[len(panels):]:
        ax.set_visible(False)
    fig.suptitle(title)
    fig.tight_layout()
    edl_plots.phase_legend(fig, spans, *palette)
    return fig


def time_panel(series, ylabel, title, spans=(), marks=(), hlines=(), palette=FSW_PALETTE):
    """A draw(ax) for curves vs time: series [(t, y, label, style)], shaded phase spans,
    vertical marks at the times in marks (reversals), horizontal lines [(y, label, style)]."""
    def draw(ax):
        shade(ax, spans, palette)
        for t, y, label, style in series:
            ax.plot(t, y, style, label=label, lw=1.2)
        for i, t in enumerate(marks):
            ax.axvline(t, color="k", ls=":", lw=0.8, label="reversal" if i == 0 else None)
        for y, label, style in hlines:
            ax.axhline(y, ls=style, color="k", lw=1.0, label=label)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=7, loc="best")
    return draw


# ---------------------------------------------------------------------------------------
# figures: each returns (png path, caption) or None when it does not apply


def fig_overview(run, out):
    fig, time_axes = edl_plots.draw_overview(run["traj"], run["summary"])
    for ax in time_axes:
        shade(ax, run["spans"])
    edl_plots.phase_legend(fig, run["spans"], *FSW_PALETTE)
    png = edl_plots.save(fig, os.path.join(out, "trajectory.png"))
    return png, ("Altitude vs planet-relative velocity with the summary.json events; sensed "
                 "acceleration, Sutton-Graves heat rate and dynamic pressure vs time "
                 "(trajectory.csv).")


def fig_bank(run, out):
    traj, fsw = run["traj"], run["fsw"]
    cmd_name, cmd = bank_command(fsw)
    if cmd is None and not any_nonzero(traj, "bank_deg"):
        return None
    t = fsw["time_s"]
    reversals = sign_changes(t, cmd) if cmd is not None else []
    series = [(traj["time_s"], traj["bank_deg"], "bank flown (trajectory.csv bank_deg)", "-")]
    if cmd is not None:
        series.insert(0, (t, cmd, f"command (fsw.csv {cmd_name})", "--"))
    if cmd_name == "guidance_bank_cmd_deg" and any_nonzero(fsw, "ctrl_bnkcmd_deg") and \
            not np.array_equal(fsw["ctrl_bnkcmd_deg"], cmd):
        series.insert(1, (t, fsw["ctrl_bnkcmd_deg"], "controller input (ctrl_bnkcmd_deg)", ":"))
    panels = [time_panel(series, "bank angle [deg]", "bank command and bank angle",
                         run["spans"], reversals)]
    if any_nonzero(fsw, "ctrl_bnkdot_dps"):
        panels.append(time_panel([(t, fsw["ctrl_bnkdot_dps"], "ctrl_bnkdot_dps", "-")],
                                 "bank rate [deg/s]", "bank rate", run["spans"], reversals))
    fig = panel_figure(f"{run['name']}: bank", panels, 1, (11, 3.8), run["spans"])
    flown = run["summary"].get("bank_reversals")
    caption = (f"{len(reversals)} reversals (sign changes of the command, dotted lines); "
               f"summary.json bank_reversals (sign changes of the flown bank): {flown}.")
    return edl_plots.save(fig, os.path.join(out, "bank.png")), caption


def burn_window(time_s, thrust_n):
    """(t0, t1): the time axis around the burns (10 % margin before the first)."""
    on = time_s[thrust_n > 0]
    t_end = float(time_s[-1])
    t0 = float(on[0]) if on.size else float(time_s[0])
    return max(float(time_s[0]), t0 - 0.1 * (t_end - t0)), t_end


def fig_propulsion(run, out):
    traj, fsw, s = run["traj"], run["fsw"], run["summary"]
    if not any_nonzero(traj, "thrust_n") and not any_nonzero(fsw, "eta", "pc_throttle"):
        return None
    spans = run["spans"]
    throttle = [(fsw["time_s"], fsw[n], f"fsw.csv {n}", "-") for n in ("eta", "pc_throttle")
                if any_nonzero(fsw, n)]
    mass = [(traj["time_s"], traj["mass_kg"], "mass (trajectory.csv mass_kg)", "-")]
    panels = [time_panel(throttle, axis_label("throttle", ""), "throttle", spans),
              time_panel([(traj["time_s"], traj["thrust_n"] / 1e3, "thrust_n", "-")],
                         "thrust [kN]", "thrust", spans),
              time_panel(mass, "mass [kg]", f"mass (propellant used "
                         f"{edl_plots.fmt(s.get('propellant_used_kg'))} kg)", spans)]
    fig = panel_figure(f"{run['name']}: engines", panels, 3, (13, 3.8), spans)
    window = burn_window(traj["time_s"], traj["thrust_n"])
    for ax in fig.axes:
        if ax.get_visible():
            ax.set_xlim(*window)
    caption = (f"Throttle, thrust and mass around the burns; propellant used "
               f"{edl_plots.fmt(s.get('propellant_used_kg'))} kg, flow integral "
               f"{edl_plots.fmt(s.get('propellant_flow_integral_kg'))} kg (summary.json).")
    return edl_plots.save(fig, os.path.join(out, "engines.png")), caption


def fig_theoretical(run, out):
    fsw, s, spans = run["fsw"], run["summary"], run["spans"]
    if "theoretical" not in run["modes"]:
        return None
    t = fsw["time_s"]
    km = [(t, fsw[n] / 1e3, n, st)
          for n, st in (("th_total_range_m", "-"), ("th_downrang_m", "--"))]
    drag = [(t, fsw["th_drag_mps2"], "drag (th_drag_mps2)", "-"),
            (t, fsw["th_drag_ref_mps2"], "reference D* (th_drag_ref_mps2)", "--")]
    panels = [time_panel(km, "range to go [km]", "range to the target", spans),
              time_panel([(t, fsw["th_crossrange_m"] / 1e3, "th_crossrange_m", "-")],
                         "crossrange [km]", "crossrange (+ right of the track)", spans),
              time_panel(drag, "drag [m/s²]", "constant-deceleration law", spans),
              time_panel([(t, fsw["th_delaz_deg"], "th_delaz_deg", "-")],
                         "azimuth error [deg]", "azimuth minus azimuth to the target", spans)]
    fig = panel_figure(f"{run['name']}: theoretical guidance", panels, spans=spans)
    miss = edl_plots.dig(s, "target", "miss_distance_m")
    caption = (f"Theoretical guidance (TH_*): range, downrange and crossrange to go, the "
               f"deceleration held against D*, the azimuth error. Miss at the stop "
               f"(summary.json target.miss_distance_m): {edl_plots.fmt(miss)} m.")
    return edl_plots.save(fig, os.path.join(out, "guidance_theoretical.png")), caption


def fig_npc(run, out):
    fsw, s, spans = run["fsw"], run["summary"], run["spans"]
    if "npc" not in run["modes"]:
        return None
    t = fsw["time_s"]
    down = edl_plots.dig(s, "target", "downrange_error_m")
    cross = edl_plots.dig(s, "target", "crossrange_error_m")
    to_go = [(t, fsw["pc_trange_m"] / 1e3, "range to the target (pc_trange_m)", "-"),
             (t, fsw["pc_drange_m"] / 1e3, "downrange to go (pc_drange_m)", "--")]
    solved = first_solution_mask(fsw)
    pred = [(t, np.where(solved, fsw["pc_pred_miss_m"], np.nan), "predicted range to go at "
             "the end (pc_pred_miss_m, + short)", "-")]
    pred_x = [(t, np.where(solved, fsw["pc_pred_crange_m"], np.nan), "predicted crossrange "
               "at the end (pc_pred_crange_m, + right)", "-")]
    hl = [(-down, "flown: −target.downrange_error_m", "--")] if down is not None else []
    hx = [(cross, "flown: target.crossrange_error_m", "--")] if cross is not None else []
    est = [(t, fsw[n], n, st) for n, st in (("pc_k_rho", "-"), ("pc_k_ld", "--"))]
    panels = [time_panel(to_go, "range [km]", "range to go, flown", spans),
              time_panel(pred, "range [m]", "predicted vs flown range miss", spans, (), hl),
              time_panel(pred_x, "crossrange [m]", "predicted vs flown crossrange", spans,
                         (), hx),
              time_panel(est, axis_label("scale factor", ""), "density and L/D estimators",
                         spans)]
    fig = panel_figure(f"{run['name']}: NPC guidance", panels, spans=spans)
    for ax in fig.axes[1:3]:
        ax.set_ylim(*robust_limits(ax))
    caption = ("NPC predictor-corrector (PC_*): range to go; the predicted range to go and "
               "crossrange at the end condition of the last solution against those flown at "
               f"the stop (summary.json target: downrange error {edl_plots.fmt(down)} m + "
               f"long, crossrange {edl_plots.fmt(cross)} m + right); the estimators.")
    return edl_plots.save(fig, os.path.join(out, "guidance_npc.png")), caption


def first_solution_mask(fsw):
    """True from the first NPC solution on (before it the predictions are 0, not values)."""
    found = (fsw["pc_pred_miss_m"] != 0) | (fsw["pc_pred_crange_m"] != 0)
    return np.cumsum(found) > 0


def robust_limits(ax):
    """y limits of the curves on ax from their 1st-99th percentiles and the lines (the first
    NPC solution can predict a miss of hundreds of km that hides the rest)."""
    ys = [edl_plots.finite(line.get_ydata()) for line in ax.get_lines()]
    ys = np.concatenate([y for y in ys if y.size] or [np.zeros(1)])
    lo, hi = np.percentile(ys, [1, 99])
    pad = 0.1 * max(hi - lo, 1.0)
    return lo - pad, hi + pad


def scenario_planet(summary, run_dir):
    """The `planet:` of the scenario file named in summary.json run.scenario_file, or None."""
    name = edl_plots.dig(summary, "run", "scenario_file")
    if not name:
        return None
    for base in ("", os.path.dirname(os.path.abspath(run_dir)), REPO):
        path = os.path.join(base, name)
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                m = re.search(r"^planet:\s*([A-Za-z]+)", f.read(), re.M)
            return m.group(1).lower() if m else None
    return None


def planet_constants(planet):
    """{gm_m3s2, eq_radius_m, polar_radius_m} of data/planets.txt ($EDL_DATA_DIR), or None."""
    data_dir = os.environ.get("EDL_DATA_DIR") or os.path.join(REPO, "data")
    path = os.path.join(data_dir, "planets.txt")
    if planet is None or not os.path.isfile(path):
        return None
    consts, section = {}, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith("["):
                section = line.strip("[]").lower()
            elif section == planet and "=" in line:
                key, value = (x.strip() for x in line.split("=", 1))
                consts[key] = float(value)
    keys = ("gm_m3s2", "eq_radius_m", "polar_radius_m")
    return consts if all(k in consts for k in keys) else None


def osculating_apoapsis_alt_m(traj, c):
    """Apoapsis altitude (above the equatorial radius, as summary.json orbit{}) of the
    Keplerian orbit through each trajectory.csv state: radius from the geodetic latitude and
    altitude on the ellipsoid, radial rate v_rel sin(fpa) (fpa is to the geocentric
    horizontal), inertial speed. NaN where the orbit is hyperbolic."""
    a, b, mu = c["eq_radius_m"], c["polar_radius_m"], c["gm_m3s2"]
    e2 = 1.0 - (b * b) / (a * a)
    lat = np.radians(traj["latitude_deg"])
    n = a / np.sqrt(1.0 - e2 * np.sin(lat) ** 2)
    h = traj["altitude_m"]
    r = np.hypot((n + h) * np.cos(lat), (n * (1.0 - e2) + h) * np.sin(lat))
    v = traj["inertial_velocity_mps"]
    rdot = traj["velocity_mps"] * np.sin(np.radians(traj["fpa_deg"]))
    energy = 0.5 * v * v - mu / r
    ang2 = r * r * (v * v - rdot * rdot)
    ecc = np.sqrt(np.maximum(1.0 + 2.0 * energy * ang2 / (mu * mu), 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        r_apo = np.where(energy < 0, -mu / (2.0 * energy) * (1.0 + ecc), np.nan)
    return r_apo - a


def hypas_apoapsis_panel(run, spans):
    """(draw(ax) of the osculating apoapsis vs the target, caption note); draw is None when
    the planet constants or the target cannot be found."""
    traj, s = run["traj"], run["summary"]
    consts = planet_constants(scenario_planet(s, run["dir"]))
    target = edl_plots.dig(s, "aerocapture", "target_apoapsis_alt_m")
    if consts is None or target is None:
        return None, "apoapsis panel left out: planet constants or target not found"
    apo = osculating_apoapsis_alt_m(traj, consts)
    final = edl_plots.dig(s, "orbit", "apoapsis_alt_m")
    draw = time_panel([(traj["time_s"], apo / 1e3, "osculating apoapsis (trajectory.csv)", "-")],
                      "apoapsis altitude [km]", "apoapsis vs target", spans, (),
                      [(target / 1e3, "target (aerocapture.target_apoapsis_alt_m)", "--")],
                      HYPAS_PALETTE)

    def draw_limited(ax):  # the orbit before the pass is far above the target: zoom on it
        draw(ax)
        ax.set_ylim(min(0.0, target / 1e3), 3.0 * target / 1e3)
    diff = f"{(apo[-1] - final):.3g} m" if final is not None and np.isfinite(apo[-1]) else "–"
    return draw_limited, (f"osculating apoapsis from the trajectory state (planet "
                          f"constants of data/planets.txt; at the stop it differs from "
                          f"summary.json orbit.apoapsis_alt_m by {diff})")


def drag_n(traj):
    """Drag force from trajectory.csv: m g0 a_sensed C_D / sqrt(C_D^2 + C_L^2) (no side force)."""
    cd, cl = traj["cd"], traj["cl"]
    with np.errstate(invalid="ignore", divide="ignore"):
        return traj["mass_kg"] * edl_plots.G0_MPS2 * traj["sensed_accel_g"] * cd / np.hypot(cd, cl)


def fig_hypas(run, out):
    traj, fsw, s = run["traj"], run["fsw"], run["summary"]
    if "hypas" not in run["modes"]:
        return None
    t, hp_phase = fsw["time_s"], fsw["hp_ac_phase"]
    spans = edl_plots.phase_spans(t, hp_phase)
    rdot = traj["velocity_mps"] * np.sin(np.radians(traj["fpa_deg"]))
    rdot_ref = np.where(hp_phase == 2, fsw["hp_rdot_ref_mps"], np.nan)
    drag_ref = np.where(hp_phase >= 1, fsw["hp_drag_ref_n"], np.nan)
    panels = [
        time_panel([(traj["time_s"], rdot, "flown ṙ = v sin(fpa) (trajectory.csv)", "-"),
                    (t, rdot_ref, "exit reference (hp_rdot_ref_mps)", "--")],
                   "radial rate [m/s]", "radial rate: exit-phase apoapsis targeting", spans,
                   palette=HYPAS_PALETTE),
        time_panel([(traj["time_s"], drag_n(traj) / 1e3, "flown m g₀ a C_D/√(C_D²+C_L²)",
                     "-"),
                    (t, drag_ref / 1e3, "reference (hp_drag_ref_n)", "--")],
                   "drag [kN]", "drag vs reference drag", spans, palette=HYPAS_PALETTE),
        time_panel([(t, fsw["hp_wedge_deg"], "inclination error (hp_wedge_deg)", "-"),
                    (t, fsw["hp_aimin_deg"], "corridor lower (hp_aimin_deg)", ":"),
                    (t, fsw["hp_aimax_deg"], "corridor upper (hp_aimax_deg)", ":")],
                   "angle [deg]", f"lateral corridor ({int(fsw['hp_bnk_sum'][-1])} reversals)",
                   spans, sign_changes(t, fsw["hp_bnkcmd_deg"]), palette=HYPAS_PALETTE)]
    apo_draw, apo_note = hypas_apoapsis_panel(run, spans)
    if apo_draw is not None:
        panels.insert(0, apo_draw)
    fig = panel_figure(f"{run['name']}: HYPAS aerocapture", panels, spans=spans,
                       palette=HYPAS_PALETTE)
    ac = s.get("aerocapture") or {}
    exit_t = t[hp_phase == 2]
    caption = (f"HYPAS (HP_*), its phases shaded (HP_AC_PHASE); {apo_note}. Exit phase from "
               f"{edl_plots.fmt(float(exit_t[0]) if exit_t.size else None)} s. Outcome "
               f"{ac.get('outcome', '–')}, apoapsis error "
               f"{edl_plots.fmt(ac.get('apoapsis_error_m'))} m, ΔV total "
               f"{edl_plots.fmt(ac.get('dv_total_mps'))} m/s (summary.json).")
    return edl_plots.save(fig, os.path.join(out, "guidance_hypas.png")), caption


FIGURES = [fig_overview, fig_bank, fig_propulsion, fig_theoretical, fig_npc, fig_hypas]

# ---------------------------------------------------------------------------------------
# tables


def header_rows(s):
    run = s.get("run") or {}
    return [("scenario", s.get("scenario", "–")),
            ("scenario file", run.get("scenario_file", "–")),
            ("status", f"{s.get('status', '–')} ({s.get('stop_reason', '–')})"),
            ("message", s.get("message", "–")), ("transport", run.get("transport", "–")),
            ("version", run.get("version", "–")),
            ("scenario CRC-32", run.get("scenario_crc32", "–")),
            ("run id", run.get("run_id", "–"))]


KEY_NUMBERS = [("final", "time_s"), ("final", "altitude_m"), ("final", "velocity_mps"),
               ("final", "mach"), ("peak", "sensed_accel_g"), ("peak", "heat_rate_wm2"),
               ("peak", "dynamic_pressure_pa"), ("peak", "heat_load_jm2"),
               ("touchdown", "speed_mps"), ("touchdown", "vertical_speed_mps"),
               ("target", "miss_distance_m"), ("target", "downrange_error_m"),
               ("target", "crossrange_error_m"), ("orbit", "apoapsis_alt_m"),
               ("orbit", "periapsis_alt_m"), ("aerocapture", "dv_total_mps")]


def key_number_rows(s):
    rows = []
    for group, key in KEY_NUMBERS:
        value = edl_plots.dig(s, group, key)
        if value is not None:
            rows.append((f"{group}.{key}", edl_plots.fmt(value, 6), edl_plots.unit_of(key)))
    for key in ("bank_reversals", "propellant_used_kg", "envelope_violations"):
        if s.get(key) is not None:
            rows.append((key, edl_plots.fmt(s[key], 6), edl_plots.unit_of(key)))
    return rows


def phase_rows(s):
    phases = s.get("phases") or {}
    return [(name, edl_plots.fmt(p.get("start_time_s"), 6), edl_plots.fmt(p.get("altitude_m"), 6),
             edl_plots.fmt(p.get("velocity_mps"), 6)) for name, p in phases.items()]


def event_rows(s):
    return [(e.get("name", "?"), edl_plots.fmt(e.get("time_s"), 6),
             edl_plots.fmt(e.get("altitude_m"), 6), edl_plots.fmt(e.get("velocity_mps"), 6),
             edl_plots.fmt(e.get("mach"), 4), edl_plots.fmt(e.get("dynamic_pressure_pa"), 4))
            for e in s.get("events", [])]


def load_run(run_dir):
    traj = edl_plots.read_columns(os.path.join(run_dir, "trajectory.csv"))
    fsw = edl_plots.read_columns(os.path.join(run_dir, "fsw.csv"))
    summary = edl_plots.read_json(os.path.join(run_dir, "summary.json"))
    for data, path, names in ((traj, "trajectory.csv", ("time_s", "altitude_m", "velocity_mps")),
                              (fsw, "fsw.csv", ("time_s",))):
        missing = [n for n in names if n not in data.dtype.names]
        if missing:
            edl_plots.die(f"{os.path.join(run_dir, path)}: no column {', '.join(missing)}")
    return {"dir": run_dir, "traj": traj, "fsw": fsw, "summary": summary,
            "name": summary.get("scenario", os.path.basename(os.path.abspath(run_dir))),
            "modes": modes_flown(fsw), "spans": fsw_phase_spans(fsw)}


def main():
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        sys.stderr.write(__doc__)
        sys.exit(2)
    run = load_run(sys.argv[1])
    out = os.path.join(run["dir"], "report")
    os.makedirs(out, exist_ok=True)
    figures = [f for f in (make(run, out) for make in FIGURES) if f is not None]
    s = run["summary"]
    sections = [
        edl_html.section("Run", edl_html.table(("item", "value"), header_rows(s), (0, 1)),
                         edl_html.note("Guidance telemetry found: " +
                                       (", ".join(run["modes"]) or "none (no TH/PC/HP columns "
                                                                   "non-zero)") + ".")),
        edl_html.section("Key numbers (summary.json)",
                         edl_html.table(("quantity", "value", "unit"), key_number_rows(s), (0, 2))),
        edl_html.section("Guidance phases (summary.json phases)",
                         edl_html.table(("phase", "start [s]", "altitude [m]", "velocity [m/s]"),
                                        phase_rows(s))) if s.get("phases") else "",
        edl_html.section("Events (summary.json events)",
                         edl_html.table(("event", "time [s]", "altitude [m]", "velocity [m/s]",
                                         "Mach [-]", "dynamic pressure [Pa]"), event_rows(s)))
        if s.get("events") else "",
        edl_html.section("Figures", *[edl_html.figure(png, cap) for png, cap in figures])]
    page = os.path.join(run["dir"], "report.html")
    n = edl_html.write_page(page, f"EDL-HIL run report: {run['name']}",
                            f"From {os.path.abspath(run['dir'])}: trajectory.csv, fsw.csv, "
                            "summary.json.", sections)
    print(f"run_report: {page} ({n} figures)")


if __name__ == "__main__":
    main()
