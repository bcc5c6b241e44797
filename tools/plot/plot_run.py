#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Plot one EDL-HIL run: altitude-velocity, g-load, heat rate and dynamic pressure.

usage: /usr/bin/python3 tools/plot/plot_run.py OUT_DIR [--show]
Reads OUT_DIR/trajectory.csv and OUT_DIR/summary.json, writes OUT_DIR/trajectory.png.
Uses Debian's python3-matplotlib and python3-numpy (scripts/bootstrap installs them).
run_report.py makes the whole HTML report of a run, these panels included.
"""
import os
import sys

import edl_plots


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    out_dir = sys.argv[1]
    traj = edl_plots.read_columns(os.path.join(out_dir, "trajectory.csv"))
    summary = edl_plots.read_json(os.path.join(out_dir, "summary.json"))
    fig, _ = edl_plots.draw_overview(traj, summary)
    png = os.path.join(out_dir, "trajectory.png")
    edl_plots.save(fig, png, dpi=110)
    print(f"plot: {png}")


if __name__ == "__main__":
    main()
