#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Writes tests/regression/csv_digests.sha256: the SHA-256 of trajectory.csv and fsw.csv of every
# shipped scenario flown in lockstep (inproc). test_scenarios.sh compares each run's files with
# these digests, so any change of a single byte of a trajectory or of the FSW telemetry fails.
# Lockstep runs are deterministic on one platform (IEEE doubles, Debian's libm, -ffp-contract
# off under -std=c11): Debug+ASan and Release builds give the same bytes. Regenerate only after
# reviewing why the outputs changed, and say so in the commit.
# usage: make_csv_digests.sh EDL_BINARY SOURCE_DIR > tests/regression/csv_digests.sha256
set -euo pipefail
edl=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scn in "$src"/scenarios/*.yaml; do
  name=$(basename "$scn" .yaml)
  "$edl" run "$scn" --transport inproc --out "$work/$name" >/dev/null 2>&1
  for f in trajectory.csv fsw.csv; do
    printf '%s  %s/%s\n' "$(sha256sum <"$work/$name/$f" | cut -d' ' -f1)" "$name" "$f"
  done
done
