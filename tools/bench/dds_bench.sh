#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# DDS lockstep benchmark: on this machine, in this run, (a) lockstep frames per second of a
# light scenario (tools/bench/dds_light.yaml: one plant step per frame) with edl-plant and
# edl-fsw as two processes over Cyclone DDS, and (b) ddsperf ping-pong round trips per second
# with a 160-byte sample (the size of a Sensors sample) in waitset mode, both on the project's
# loopback configuration. Prints medians over REPEATS interleaved rounds, the ratio (goal:
# lockstep >= 50 % of the ddsperf round-trip rate) and the frame round-trip p50/p99.
# Figures, not assertions: these machines are shared and noisy.
# usage: tools/bench/dds_bench.sh [BUILD_DIR (Release; default build)] [REPEATS (default 5)]
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build}
repeats=${2:-5}
bin=$build/tools/edl
domain=${EDL_BENCH_DOMAIN:-201}
work=$(mktemp -d)
trap 'rm -rf "$work"; kill $(jobs -p) 2>/dev/null || true' EXIT
export CYCLONEDDS_URI="file://$src/config/cyclonedds-loopback.xml"
command -v ddsperf >/dev/null || { echo "ddsperf not found (Debian: cyclonedds-tools)"; exit 2; }

median() { sort -g | awk '{a[NR]=$1} END{print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

for i in $(seq "$repeats"); do
  # (a) lockstep over DDS
  "$bin/edl-fsw" --domain "$domain" --quiet &
  "$bin/edl-plant" "$src/tools/bench/dds_light.yaml" --domain "$domain" --out "$work/run" --quiet >/dev/null
  wait
  /usr/bin/python3 - "$work/run/summary.json" >>"$work/lockstep.txt" <<'PY'
import json, sys
l = json.load(open(sys.argv[1]))["lockstep"]
r = l["frame_round_trip_us"]
print(l["frames_per_s"], r["p50"], r["p99"], l["frames"])
PY
  # (b) ddsperf ping-pong, 160-byte samples, waitsets, 4 s (the first second discarded)
  ddsperf -i "$domain" -D 6 pong waitset >/dev/null 2>&1 &
  sleep 0.5
  ddsperf -i "$domain" -D 5 ping size 160 waitset 2>/dev/null |
    awk '/ size 160 mean/ {for (k = 1; k <= NF; k++) if ($k == "cnt") print $(k+1)}' |
    tail -n +2 | median >>"$work/ddsperf.txt"
  wait
done

lock_fps=$(cut -d' ' -f1 "$work/lockstep.txt" | median)
p50=$(cut -d' ' -f2 "$work/lockstep.txt" | median)
p99=$(cut -d' ' -f3 "$work/lockstep.txt" | median)
frames=$(head -1 "$work/lockstep.txt" | cut -d' ' -f4)
rt=$(median <"$work/ddsperf.txt")
echo "machine              $(nproc) CPUs, $(uname -r), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "rounds               $repeats (interleaved), medians below"
printf 'lockstep over DDS    %.0f frames/s (%s frames of dds_light; frame round trip p50 %.1f us, p99 %.1f us)\n' \
  "$lock_fps" "$frames" "$p50" "$p99"
printf 'ddsperf ping-pong    %.0f round trips/s (160-byte samples, waitset)\n' "$rt"
awk -v a="$lock_fps" -v b="$rt" 'BEGIN{printf "ratio                %.0f %% of the ddsperf round-trip rate (goal >= 50 %%)\n", 100*a/b}'
