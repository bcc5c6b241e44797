#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# HYPAS on held-out cases (docs/guidance/hypas.md#held-out-robustness): the first 20 trials of
# scenarios/campaigns/hypas_heldout.yaml for the Venus aerocapture, none of them a case the gains
# were tuned or checked on. Runs are reproducible by index, so the counts are exact: every trial
# captured, and no fewer within the 90 m/s budget (17) and within 5 % of the target apoapsis
# (18) than measured when the figures in the docs were made. A guidance change that loses one
# trial fails; one that gains should update the docs and these counts.
# usage: test_hypas_heldout.sh EDL SOURCE_DIR
set -u
edl=$1
src=$2
work=$(mktemp -d /tmp/edl-test-hypas-heldout.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$edl" mc "$src/scenarios/venus_aerocapture.yaml" \
  --dispersions "$src/scenarios/campaigns/hypas_heldout.yaml" --trials 20 --jobs 2 \
  --out "$work/venus" --quiet --no-report >/dev/null || { echo "FAIL: edl mc: exit $?"; exit 1; }
/usr/bin/python3 - "$work/venus" <<'PY'
import csv, json, sys
c = json.load(open(sys.argv[1] + "/campaign.json"))
rows = list(csv.DictReader(open(sys.argv[1] + "/trials.csv")))
ac = c["aerocapture"]
near = sum(1 for r in rows if abs(float(r["aerocapture.apoapsis_error_pct"])) < 5.0)
print("held-out Venus, 20 trials: captured %d, within 90 m/s %d, within 5 %% apoapsis %d"
      % (ac["captured"], ac["within_budget"], near))
ok = ac["trials"] == 20 and ac["captured"] == 20 and ac["within_budget"] >= 17 and near >= 18
print("PASS" if ok else "FAIL: fewer than 20 captured, 17 within budget or 18 within 5 %")
sys.exit(0 if ok else 1)
PY
