#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# edl mc on a real Slurm (docs/monte-carlo.md): starts a single-node cluster from Debian's
# slurm-wlm and munge as local daemons in a scratch folder (its own munge key and socket,
# ports 26817/26818, no cgroups), flies a campaign as the job array that
# `edl mc --emit-slurm` writes plus the merge job after it, and checks that the merged
# trials.csv, traj.bin and campaign.json are byte-identical to the campaign flown in one
# process. The daemons are stopped however the test ends. Needs root (slurmd runs jobs as
# the submitting user; here root).
# usage: test_mc_slurm.sh EDL SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d /tmp/edl-test-slurm.XXXXXX)
host=$(hostname)
failed=0
fail() { echo "FAIL: $*"; failed=1; }
stop() {
  SLURM_CONF=$work/slurm.conf scontrol shutdown >/dev/null 2>&1
  for p in slurmctld slurmd munged; do
    [ -f "$work/$p.pid" ] && kill "$(cat "$work/$p.pid")" 2>/dev/null
  done
  sleep 0.5
  rm -rf "$work"
}
trap stop EXIT
for b in munged mungekey slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$b" >/dev/null || { echo "FAIL: $b missing (scripts/bootstrap installs slurm-wlm and munge)"; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "FAIL: the local Slurm needs root (slurmd)"; exit 1; }

mkdir -p "$work/state" "$work/spool" "$work/log"
mungekey -c -f -k "$work/munge.key" >/dev/null && chmod 600 "$work/munge.key"
munged -f --key-file="$work/munge.key" --socket="$work/munge.socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge.seed" ||
  { echo "FAIL: munged did not start: $(tail -3 "$work/munged.log")"; exit 1; }
cat >"$work/slurm.conf" <<CONF
ClusterName=edltest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=26817
SlurmdPort=26818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=edl Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF" && slurmd -f "$SLURM_CONF" ||
  { echo "FAIL: slurmctld/slurmd did not start"; tail -5 "$work"/log/*.log; exit 1; }
for _ in $(seq 1 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %t | grep -q idle || { echo "FAIL: the node never became idle"; sinfo; exit 1; }

scn=$src/scenarios/mer_ballistic.yaml
disp=$src/tests/integration/fixtures/mc_mer.yaml
"$edl" mc "$scn" --dispersions "$disp" --trials 18 --jobs 1 --quiet --no-report --out "$work/one" >/dev/null ||
  fail "one process: exit $?"
"$edl" mc "$scn" --dispersions "$disp" --trials 18 --jobs 1 --emit-slurm --shards 3 \
  --out "$work/slurm_mc" >/dev/null || fail "--emit-slurm: exit $?"
"$work/slurm_mc/slurm/submit.sh" || fail "submit.sh: exit $?"
for _ in $(seq 1 240); do
  [ -f "$work/slurm_mc/campaign.json" ] && [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 0.5
done
[ -f "$work/slurm_mc/campaign.json" ] || {
  fail "no merged campaign after 120 s"
  squeue
  tail -3 "$work"/slurm_mc/slurm/*.log
}
for f in trials.csv traj.bin campaign.json; do
  cmp -s "$work/one/$f" "$work/slurm_mc/$f" || fail "Slurm array + merge: $f differs"
done
[ $failed -eq 0 ] && echo "edl mc on Slurm: 3 array tasks and the merge job, byte-identical to one process"
exit $failed
