#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# PIL on an aarch64 Linux flight computer (docs/embedded.md): edl-fsw cross-built for aarch64
# against Debian's arm64 Cyclone DDS runs under qemu-aarch64 (qemu-user) and serves the host's
# x86-64 edl-plant over DDS on loopback; the run is compared with the host's inproc run.
# usage: test_pil_aarch64.sh TOOLS_DIR A64_EDL_FSW SCENARIO OUT_DIR DOMAIN [--bound ...]
set -euo pipefail
tools=$1 fsw=$2 scenario=$3 out=$4 domain=$5
shift 5
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
mkdir -p "$out"
"$tools/edl" run "$scenario" --transport inproc --out "$out/host" --quiet >/dev/null
start=$(date +%s.%N)
timeout 300 qemu-aarch64 "$fsw" --domain "$domain" --run-id 7117 --quiet 2>"$out/fsw.log" &
fsw_pid=$!
plant_rc=0
timeout 300 "$tools/edl-plant" "$scenario" --domain "$domain" --run-id 7117 --out "$out/a64" \
  --quiet >"$out/plant.log" 2>&1 || plant_rc=$?
fsw_rc=0
wait "$fsw_pid" || fsw_rc=$?
end=$(date +%s.%N)
if [ "$plant_rc" -ne 0 ] || [ "$fsw_rc" -ne 0 ]; then
  cat "$out/plant.log" "$out/fsw.log"
  echo "FAIL: plant exited $plant_rc, aarch64 FSW $fsw_rc"
  exit 1
fi
frames=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['lockstep']['frames'])" "$out/a64/summary.json")
python3 -c "import sys; w=float(sys.argv[2])-float(sys.argv[1]); print(f'pil-aarch64: {sys.argv[3]} frames over DDS in {w:.1f} s wall')" "$start" "$end" "$frames"
python3 "$here/compare_runs.py" "$out/host" "$out/a64" "$@"
