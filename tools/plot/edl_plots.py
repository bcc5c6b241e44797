# SPDX-License-Identifier: Apache-2.0
"""Shared helpers of the EDL-HIL plot and report scripts (tools/plot/).

Input reading with clear errors (a missing or unreadable file is named, exit status 2), axis
labels with SI units from the column-name suffixes (docs/outputs.md: `name_unit`), the guidance
phases of fsw_phase_t, and the four trajectory panels of plot_run.py (altitude-velocity,
g-load, heat rate, dynamic pressure). Standard library, numpy and matplotlib (Agg) only.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# fsw_phase_t (docs/generated/icd-messages.md, docs/guidance/theoretical.md#phases)
PHASE_NAMES = {0: "init", 1: "entry", 2: "decel_hold", 3: "lift_up", 4: "heading_align",
               5: "powered_descent", 6: "terminal_hold", 7: "touchdown"}
PHASE_COLOURS = {0: "#dddddd", 1: "#cfe2f3", 2: "#fce5cd", 3: "#d9ead3", 4: "#ead1dc",
                 5: "#f4cccc", 6: "#fff2cc", 7: "#d0e0e3"}

# Column-name suffix -> SI unit, longest suffixes first (docs/style.md "Names and units").
_UNITS = [("_mps2", "m/s²"), ("_kgm3", "kg/m³"), ("_jm2", "J/m²"), ("_jkg", "J/kg"),
          ("_wm2", "W/m²"), ("_mps", "m/s"), ("_dps", "deg/s"), ("_deg", "deg"),
          ("_pct", "%"), ("_kg", "kg"), ("_pa", "Pa"), ("_m", "m"), ("_s", "s"),
          ("_n", "N"), ("_k", "K"), ("_g", "g₀")]
_PREFIXABLE = {"m", "Pa", "W/m²", "J/m²", "J/kg", "N"}
G0_MPS2 = 9.80665  # standard gravity: the `_g` columns are in Earth g


def die(message):
    """Prints `script: message` to stderr and exits with status 2 (bad input)."""
    sys.stderr.write(f"{os.path.basename(sys.argv[0])}: {message}\n")
    sys.exit(2)


def require_file(path):
    """Returns path if it is a readable file, else exits 2 naming it."""
    if not os.path.isfile(path):
        die(f"{path}: no such file")
    return path


def read_json(path):
    """Parses a JSON file; a missing file or bad JSON exits 2 with the file named."""
    try:
        with open(require_file(path), encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        die(f"{path}: {e}")
    return None


def read_columns(path):
    """Reads a numeric CSV with a header row (trajectory.csv, fsw.csv) into a numpy record
    array addressed by column name; exits 2 on a missing, empty or unparsable file."""
    try:
        data = np.genfromtxt(require_file(path), delimiter=",", names=True, deletechars="",
                             invalid_raise=True)
    except (OSError, ValueError) as e:
        die(f"{path}: {e}")
    if data.dtype.names is None or data.size < 2:
        die(f"{path}: fewer than two rows")
    return np.atleast_1d(data)


def dig(obj, *keys):
    """obj[k0][k1]... or None when any level is missing (read the lead's files defensively)."""
    for k in keys:
        if not isinstance(obj, dict) or k not in obj:
            return None
        obj = obj[k]
    return obj


def unit_of(name):
    """The SI unit a column or metric name states by its suffix ('' when dimensionless)."""
    base = name.rsplit(".", 1)[-1]
    for suffix, unit in _UNITS:
        if base.endswith(suffix):
            return unit
    return ""


def quantity(name):
    """The quantity a name states, without its group and unit: 'peak.heat_rate_wm2' ->
    'heat rate'."""
    base = name.rsplit(".", 1)[-1]
    for suffix, _ in _UNITS:
        if base.endswith(suffix) and len(base) > len(suffix):
            base = base[:-len(suffix)]
            break
    return base.replace("_", " ")


def scaled_unit(name, values):
    """(scale, unit): the unit of name with an SI prefix (k, M) for large magnitudes, unless
    the values then spread over less than one unit (a histogram of 12 000 ± 1 m stays in m)."""
    unit = unit_of(name)
    v = finite(values)
    if unit not in _PREFIXABLE or v.size == 0:
        return 1.0, unit
    peak, spread = float(np.max(np.abs(v))), float(np.ptp(v))
    for scale, prefix, above in ((1e-6, "M", 1e7), (1e-3, "k", 1e4)):
        if peak >= above and (spread * scale >= 1.0 or v.size == 1):
            return scale, prefix + unit
    return 1.0, unit


def axis_label(text, unit):
    """'text [unit]', or 'text [-]' for a dimensionless quantity."""
    return f"{text} [{unit or '-'}]"


def phase_spans(time_s, phase):
    """[(t0, t1, code)] for each run of one phase code in fsw.csv."""
    spans = []
    start = 0
    for i in range(1, len(phase) + 1):
        if i == len(phase) or phase[i] != phase[start]:
            end_t = time_s[i] if i < len(phase) else time_s[-1]
            spans.append((float(time_s[start]), float(end_t), int(phase[start])))
            start = i
    return spans


def shade_spans(ax, spans, colours):
    """Shades each (t0, t1, code) span on a time axis in the colour of its code."""
    for t0, t1, code in spans:
        ax.axvspan(t0, t1, color=colours.get(code, "#eeeeee"), alpha=0.6, lw=0, zorder=0)


def phase_legend(fig, spans, names, colours):
    """One legend for the whole figure below the panels, a patch per phase code shaded, and
    the layout redone to leave room for it."""
    codes = sorted({code for _, _, code in spans})
    handles = [matplotlib.patches.Patch(color=colours.get(c, "#eeeeee"), alpha=0.6,
                                        label=names.get(c, f"phase {c}")) for c in codes]
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8,
                   frameon=False, title="phases shaded", title_fontsize=8)
        fig.tight_layout(rect=(0, 0.35 / fig.get_figheight() + 0.02, 1, 1))


def mark_events(ax, events):
    """Marks summary.json events on an altitude [km] vs velocity [km/s] panel."""
    for ev in events:
        if ev.get("velocity_mps") is None or ev.get("altitude_m") is None:
            continue
        x, y = ev["velocity_mps"] / 1e3, ev["altitude_m"] / 1e3
        ax.plot([x], [y], "o", ms=4)
        ax.annotate(ev.get("name", ""), (x, y), fontsize=7, xytext=(4, 4),
                    textcoords="offset points")


# The time panels of the trajectory overview: column, scale, label.
OVERVIEW_TIME_PANELS = [("sensed_accel_g", 1.0, "sensed acceleration [g₀]"),
                        ("heat_rate_wm2", 1e-3, "Sutton-Graves heat rate [kW/m²]"),
                        ("dynamic_pressure_pa", 1e-3, "dynamic pressure [kPa]")]


def draw_overview(traj, summary):
    """The four panels of one run (plot_run.py): altitude-velocity with the events, g-load,
    heat rate and dynamic pressure vs time. Returns (figure, the three time axes)."""
    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
    fig.suptitle(f"{summary.get('scenario', '?')}: {summary.get('status', '?')} "
                 f"({summary.get('stop_reason', '?')})")
    a = ax[0][0]
    a.plot(traj["velocity_mps"] / 1e3, traj["altitude_m"] / 1e3)
    a.set_xlabel("planet-relative velocity [km/s]")
    a.set_ylabel("altitude [km]")
    a.set_title("altitude vs velocity")
    a.grid(True, alpha=0.3)
    mark_events(a, summary.get("events", []))
    time_axes = [ax[0][1], ax[1][0], ax[1][1]]
    for a, (key, scale, label) in zip(time_axes, OVERVIEW_TIME_PANELS):
        a.plot(traj["time_s"], traj[key] * scale)
        a.set_xlabel("time [s]")
        a.set_ylabel(label)
        a.set_title(label.split(" [")[0] + " vs time")
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    return fig, time_axes


def save(fig, path, dpi=100):
    """Writes the figure as PNG and closes it; returns the path."""
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def finite(values):
    """The finite entries of an array as float."""
    v = np.asarray(values, dtype=float)
    return v[np.isfinite(v)]


def is_varying(values):
    """True when at least two finite values differ beyond rounding."""
    v = finite(values)
    if v.size < 2:
        return False
    return float(np.ptp(v)) > 1e-9 * max(1.0, float(np.max(np.abs(v))))


def fmt(x, digits=4):
    """A number for tables: %.4g, '–' when missing or not finite."""
    if x is None or isinstance(x, str):
        return "–" if x is None else x
    if isinstance(x, float) and not math.isfinite(x):
        return "–"
    return f"{x:.{digits}g}"
