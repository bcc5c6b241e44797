#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# PIL on the Cortex-M7 (docs/embedded.md): flies FIXTURE on the host (inproc) and on the emulated
# Cortex-M7 (edl run --transport pil-m7: QEMU's mps2-an500 booting the image, the lockstep over
# its UART in SLCAN), prints the PIL run's wall time, and compares the two runs
# (compare_runs.py: byte-identical, or the end-of-run differences within the given bounds).
# usage: test_pil_m7.sh EDL FIXTURE OUT_DIR [--bound METRIC=VALUE ...]
set -euo pipefail
edl=$1 fixture=$2 out=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"
mkdir -p "$out"
"$edl" run "$fixture" --transport inproc --out "$out/host" --quiet >/dev/null
start=$(date +%s.%N)
if ! timeout 600 "$edl" run "$fixture" --transport pil-m7 --out "$out/m7" --quiet >"$out/m7.log" 2>&1; then
  cat "$out/m7.log"
  echo "FAIL: the PIL run on the Cortex-M7 did not complete"
  exit 1
fi
end=$(date +%s.%N)
grep -E "edl-fsw-m7: (Stop|serial|can)" "$out/m7.log" || true
frames=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['lockstep']['frames'])" "$out/m7/summary.json")
python3 -c "import sys; w=float(sys.argv[2])-float(sys.argv[1]); print(f'pil-m7: {sys.argv[3]} frames in {w:.1f} s wall')" "$start" "$end" "$frames"
python3 "$here/compare_runs.py" "$out/host" "$out/m7" "$@"
