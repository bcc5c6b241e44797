#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# run_fuzzer.sh HARNESS CORPUS WORKDIR SECONDS: one bounded libFuzzer run of HARNESS (a
# tests/fuzz harness) from the seed corpus CORPUS, which it only reads: new inputs go to
# WORKDIR/new, a crasher to WORKDIR/artifacts/. Exit status: the harness's (0: nothing found).
# Used by ctest -L fuzz and scripts/fuzz (docs/testing.md#fuzzing).
set -eu
harness=$1 corpus=$2 work=$3 seconds=$4
rm -rf "$work"
mkdir -p "$work/new" "$work/artifacts"
exec "$harness" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/new" "$corpus"
