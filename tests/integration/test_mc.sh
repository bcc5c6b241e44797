#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# edl mc end to end (docs/monte-carlo.md) on scenarios/mer_ballistic.yaml with
# tests/integration/fixtures/mc_mer.yaml: the same campaign gives byte-identical trials.csv,
# traj.bin and campaign.json with 1 and 2 worker threads, after a kill -9 and --resume, as
# three shards merged, and over MPI with 2 ranks; --trial K re-flies trial K with the metrics
# of its row; bad input is refused at its line with exit 2 and nothing written; a folder of
# another campaign is refused.
# usage: test_mc.sh EDL EDL_MC_MPI|"" SOURCE_DIR
set -u
edl=$1
mpi_mc=$2
src=$3
py=/usr/bin/python3
work=$(mktemp -d /tmp/edl-test-mc.XXXXXX)
trap 'rm -rf "$work"' EXIT
scn=$src/scenarios/mer_ballistic.yaml
disp=$src/tests/integration/fixtures/mc_mer.yaml
n=24
failed=0
fail() { echo "FAIL: $*"; failed=1; }
mc() { "$edl" mc "$scn" --dispersions "$disp" --trials $n --quiet --no-report "$@"; }
same() { # dir_a dir_b what
  for f in trials.csv traj.bin campaign.json; do
    cmp -s "$1/$f" "$2/$f" || fail "$3: $f differs from the 1-job campaign"
  done
}

mc --jobs 1 --out "$work/one" >/dev/null || fail "1 job: exit $?"
[ "$(($(wc -l <"$work/one/trials.csv") - 1))" -eq $n ] || fail "1 job: not $n rows"
mc --jobs 2 --out "$work/two" >/dev/null || fail "2 jobs: exit $?"
same "$work/one" "$work/two" "2 jobs"

# kill -9 part-way, then resume
"$edl" mc "$scn" --dispersions "$disp" --trials $n --quiet --no-report --jobs 2 --out "$work/kill" \
  >/dev/null 2>&1 &
pid=$! # edl itself (a shell function in the background would be a subshell)
for _ in $(seq 1 100); do
  rows=$(($( { wc -l <"$work/kill/trials.csv"; } 2>/dev/null || echo 1) - 1))
  [ "$rows" -ge 5 ] && break
  sleep 0.05
done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
rows=$(($(wc -l <"$work/kill/trials.csv") - 1))
[ "$rows" -gt 0 ] && [ "$rows" -lt $n ] || fail "kill: $rows rows written before the kill (want 1..$((n - 1)))"
mc --jobs 2 --out "$work/kill" >/dev/null 2>&1
[ $? -eq 1 ] || fail "a second start without --resume must be refused (exit 1)"
# a campaign folder is one process's at a time
"$edl" mc "$scn" --dispersions "$disp" --trials $n --quiet --no-report --jobs 1 --out "$work/kill" --resume \
  >/dev/null 2>&1 &
pid=$!
sleep 0.3
out=$(mc --jobs 1 --out "$work/kill" --resume 2>&1)
[ $? -eq 1 ] && echo "$out" | grep -q "in use by another edl mc" ||
  fail "a second process on a campaign folder in use: $out"
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
mc --jobs 2 --out "$work/kill" --resume >/dev/null || fail "resume: exit $?"
same "$work/one" "$work/kill" "kill -9 at $rows and --resume"

# three shards and the merge
for r in 0:10 10:17 17:$n; do
  mc --jobs 2 --trial-range $r --out "$work/shards/shard-${r%:*}" >/dev/null || fail "shard $r"
done
"$edl" mc --merge "$work/shards" --no-report >/dev/null || fail "merge: exit $?"
same "$work/one" "$work/shards" "3 shards merged"

# MPI, 2 ranks
if [ -n "$mpi_mc" ]; then
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    mpirun --oversubscribe -n 2 "$mpi_mc" "$scn" --dispersions "$disp" --trials $n --jobs 1 \
    --quiet --out "$work/mpi" >/dev/null || fail "mpirun -n 2: exit $?"
  same "$work/one" "$work/mpi" "MPI, 2 ranks"
else
  fail "edl-mc (MPI) was not built: install openmpi-bin and libopenmpi-dev (scripts/bootstrap)"
fi

# one trial alone, with full outputs: its summary has the metrics of its row
mc --trial 7 --out "$work/t7" >/dev/null || fail "--trial 7: exit $?"
"$py" - "$work/one/trials.csv" "$work/t7/summary.json" <<'PY' || fail "--trial 7 differs from row 7"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
s = json.load(open(sys.argv[2]))
row = rows[7]
for name in ("peak.sensed_accel_g", "final.altitude_m", "final.mach", "events.mach_5.time_s"):
    node = s
    for part in name.split("."):
        node = node[part] if not isinstance(node, list) else {e["name"]: e for e in node}[part]
    # cJSON prints 15 digits when they read back to within DBL_EPSILON: summary.json is exact
    # to 1 part in 4.5e15, trials.csv (%.17g) to the bit
    if abs(float(row[name]) - float(node)) > 2.3e-16 * abs(float(node)):
        sys.exit(f"{name}: row {row[name]}, --trial {node}")
PY

# statistics: the success fractions and intervals are consistent with the rows
"$py" - "$work/one/trials.csv" "$work/one/campaign.json" <<'PY' || fail "campaign.json"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
c = json.load(open(sys.argv[2]))
ok = sum(1 for r in rows if r["status"] == "completed" and float(r["peak.sensed_accel_g"]) < 8)
s = c["success"][0]
assert s["criterion"] == "peak.sensed_accel_g < 8" and s["successes"] == ok, s
assert s["ci95"][0] <= s["fraction"] <= s["ci95"][1], s
m = c["inputs"]["initial.fpa_deg"]
assert m["n"] == len(rows) and abs(m["mean"] + 11.49) < 4 * 0.1 / len(rows) ** 0.5, m
g = sorted(float(r["peak.sensed_accel_g"]) for r in rows)
assert c["metrics"]["peak.sensed_accel_g"]["max"] == g[-1]
PY

# bad input: refused at its line, exit 2, nothing written
bad=$work/bad.yaml
printf 'dispersions:\n  initial.fpa_deg: {normal: {sigma: 0}}\n' >"$bad"
out=$("$edl" mc "$scn" --dispersions "$bad" --trials 3 --out "$work/bad_out" 2>&1)
rc=$?
[ $rc -eq 2 ] || fail "bad dispersions: exit $rc, want 2"
echo "$out" | grep -q "bad.yaml:2:37: dispersions.initial.fpa_deg.normal.sigma: must be > 0" ||
  fail "bad dispersions: message: $out"
[ ! -e "$work/bad_out" ] || fail "bad dispersions: the output folder was created"
out=$("$edl" mc "$scn" --dispersions "$disp" --trials $n --seed 12 --out "$work/one" 2>&1)
[ $? -eq 1 ] && echo "$out" | grep -q "holds another campaign" ||
  fail "another campaign's folder: $out"

[ $failed -eq 0 ] && echo "edl mc: identical with 1 and 2 jobs, resume, 3 shards, MPI; --trial, statistics, bad input ok"
exit $failed
