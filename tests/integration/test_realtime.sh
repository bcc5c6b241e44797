#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `edl run --realtime` end to end (issue 5): a 4 s scenario (200 frames at 50 Hz) over DDS
# (two processes) and inproc (two threads). Each run must complete, take at least the 4 s of
# simulated time in wall time (it is paced), write timing.json with every expected field, and
# end within a loose tolerance of the lockstep reference (real time may fly a few frames on
# held Commands on a loaded machine); when no frame missed its Commands the trajectory must
# be bit-identical to the lockstep one. --rt-strict with a refused knob (pinning to a CPU that
# does not exist) must exit 1 before running. No absolute timings are asserted.
# usage: test_realtime.sh EDL SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"
scn=$src/tests/integration/fixtures/rt_short.yaml

transports="inproc"
if "$edl" --help | grep -q "dds: edl-plant"; then transports="dds inproc"; fi
for t in $transports; do
  out=$work/$t
  start=$(date +%s.%N)
  "$edl" run "$scn" --transport "$t" --realtime --quiet --out "$out" >"$work/$t.log" 2>&1
  rc=$?
  wall=$(echo "$(date +%s.%N) - $start" | bc)
  check "$t realtime run exits 0" "$rc" "$(tail -5 "$work/$t.log")"
  check "$t paced (wall $wall s >= 3.9 s)" "$(echo "$wall < 3.9" | bc)" "not paced"
  python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
d = json.load(open(os.path.join(out, "timing.json")))
errors = []
def need(obj, path):
    cur = obj
    for k in path.split("."):
        if not isinstance(cur, dict) or k not in cur:
            errors.append("missing " + path)
            return None
        cur = cur[k]
    return cur
for p in ["mode", "transport", "host.kernel", "host.cpus", "host.load_average",
          "plant.knobs.mlockall", "plant.knobs.sched_fifo", "plant.knobs.timer_slack",
          "plant.frames", "plant.commands_on_time", "plant.commands_missed", "plant.commands_late",
          "plant.plant_overruns", "plant.wakeup_latency.p99_us",
          "plant.sensor_to_command_round_trip.p999_us", "fsw.knobs.sched_fifo",
          "fsw.wakeup_latency.p50_us", "fsw.wakeup_latency.p999_us", "fsw.wakeup_latency.max_us",
          "fsw.overruns.cycle_slips", "fsw.overruns.frames_skipped", "fsw.sensors.fresh",
          "fsw.sensors.stale", "fsw.sensors.missed", "fsw.sensors.late", "fsw.groups",
          "realtime_minus_lockstep.altitude_m", "realtime_minus_lockstep.velocity_mps"]:
    need(d, p)
if not errors:
    names = [g["name"] for g in d["fsw"]["groups"]]
    if names != ["bus_in", "nav", "guidance", "control", "telemetry", "commands", "bus_out"]:
        errors.append("group order %s" % names)
    tlm = [g for g in d["fsw"]["groups"] if g["name"] == "telemetry"][0]
    nav = [g for g in d["fsw"]["groups"] if g["name"] == "nav"][0]
    if tlm["divisor"] != 5 or tlm["runs"] * 5 < nav["runs"] - 5:
        errors.append("telemetry divisor/runs %s" % tlm)
    if d["plant"]["frames"] != 201:
        errors.append("plant frames %d" % d["plant"]["frames"])
    if d["plant"]["commands_on_time"] + d["plant"]["commands_missed"] != d["plant"]["frames"]:
        errors.append("plant counters do not add up")
    if d["fsw"]["wakeup_latency"]["n"] < 190:
        errors.append("fsw wake-ups %d" % d["fsw"]["wakeup_latency"]["n"])
    diff = d["realtime_minus_lockstep"]
    if abs(diff["time_s"]) > 0 or abs(diff["altitude_m"]) > 50.0 or abs(diff["velocity_mps"]) > 1.0:
        errors.append("too far from lockstep: %s" % diff)
    if d["plant"]["commands_missed"] == 0:
        a = open(os.path.join(out, "trajectory.csv")).read()
        b = open(os.path.join(out, "lockstep_reference", "trajectory.csv")).read()
        if a != b:
            errors.append("no missed frame, yet the trajectory differs from lockstep")
print("\n".join(errors))
sys.exit(1 if errors else 0)
PY
  check "$t timing.json fields and lockstep difference" $? "see above"
done

"$edl" run "$scn" --transport inproc --realtime --rt-cpu 1023 --rt-strict --quiet \
  --out "$work/strict" >"$work/strict.log" 2>&1
rc=$?
check "--rt-strict with a refused knob exits 1" "$([ "$rc" -eq 1 ] && echo 0 || echo 1)" "rc $rc"
grep -q "affinity 1023: refused (errno 22" "$work/strict.log"
check "--rt-strict names the refused knob and errno" $? "$(cat "$work/strict.log")"
[ ! -e "$work/strict/trajectory.csv" ]
check "--rt-strict refusal runs nothing" $? "outputs written"

finish
