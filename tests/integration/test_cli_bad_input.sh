#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Bad input through the real CLI: every broken scenario of tests/unit/scenario/bad/ must make
# `edl validate` and `edl run` exit 2 with the expected file:line:column message, and `edl run`
# must write nothing. Also: usage errors exit 2; --help and --version exit 0.
# usage: test_cli_bad_input.sh EDL_BINARY SOURCE_DIR
set -u
edl=$1
src=$2
bad=$src/tests/unit/scenario/bad
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=check_lib.sh
. "$(dirname "$0")/check_lib.sh"

while read -r file expected; do
  case "$file" in ''|'#'*) continue ;; esac
  out=$work/out_${file%.yaml}
  "$edl" validate "$bad/$file" >"$work/v.out" 2>"$work/v.err"; rc=$?
  check "validate $file exit" $([ $rc -eq 2 ]; echo $?) "exit $rc, expected 2"
  grep -qF -- "$expected" "$work/v.err"; check "validate $file message" $? "stderr lacks: $expected"
  "$edl" run "$bad/$file" --out "$out" >"$work/r.out" 2>"$work/r.err"; rc=$?
  check "run $file exit" $([ $rc -eq 2 ]; echo $?) "exit $rc, expected 2"
  grep -qF -- "$expected" "$work/r.err"; check "run $file message" $? "stderr lacks: $expected"
  [ ! -e "$out" ]; check "run $file wrote nothing" $? "$out exists"
done <"$bad/EXPECTED.txt"

"$edl" run "$work/missing.yaml" --out "$work/m" 2>"$work/m.err"; rc=$?
check "missing file exit" $([ $rc -eq 2 ]; echo $?) "exit $rc"
grep -qF "missing.yaml: cannot open" "$work/m.err"; check "missing file message" $? "$(cat "$work/m.err")"
"$edl" frobnicate >/dev/null 2>&1; rc=$?
check "unknown command exit" $([ $rc -eq 2 ]; echo $?) "exit $rc"
"$edl" run "$src/scenarios/mer_ballistic.yaml" --transport carrier-pigeon --out "$work/p" 2>"$work/p.err"; rc=$?
check "unknown transport exit" $([ $rc -eq 2 ] && [ ! -e "$work/p" ]; echo $?) "exit $rc"
# Bad bus options: refused with the option named, before any process starts or file is written.
bindir=$(dirname "$edl")
mer=$src/scenarios/mer_ballistic.yaml
while IFS='|' read -r args expected; do
  # shellcheck disable=SC2086
  "$edl" run "$mer" $args --out "$work/o" >/dev/null 2>"$work/o.err"; rc=$?
  check "edl run $args exit" $([ $rc -eq 2 ] && [ ! -e "$work/o" ]; echo $?) "exit $rc"
  grep -qF -- "$expected" "$work/o.err"; check "edl run $args message" $? "$(cat "$work/o.err")"
done <<'CASES'
--domain 231|--domain: '231' is not a DDS domain id (0..230)
--domain -1|--domain: '-1' is not a DDS domain id
--transport can --domain 3|--domain is a DDS option
--can-log x.log|--can-log and --can-classic need --transport can
--transport can --can-bitrate fast|--can-bitrate: 'fast' is not a bit rate
CASES
EDL_DDS_DOMAIN=banana "$edl" run "$mer" --out "$work/o" 2>"$work/e.err"; rc=$?
check "bad EDL_DDS_DOMAIN" $([ $rc -eq 2 ] && grep -qF "EDL_DDS_DOMAIN: 'banana'" "$work/e.err"; echo $?) "exit $rc: $(cat "$work/e.err")"
if [ -x "$bindir/edl-fsw" ]; then
  "$bindir/edl-fsw" --frame-timeout -3 2>"$work/f.err"; rc=$?
  check "edl-fsw bad timeout" $([ $rc -eq 2 ] && grep -qF -- "--frame-timeout: '-3'" "$work/f.err"; echo $?) "exit $rc: $(cat "$work/f.err")"
  "$bindir/edl-plant" "$work/missing.yaml" 2>"$work/pl.err"; rc=$?
  check "edl-plant bad scenario" $([ $rc -eq 2 ] && grep -qF "missing.yaml: cannot open" "$work/pl.err"; echo $?) "exit $rc"
fi
"$edl" --help | grep -q "usage: edl run"; check "--help" $? "no usage text"
"$edl" --version | grep -qE "^edl [0-9]+\.[0-9]+\.[0-9]+$"; check "--version" $? "bad version line"

finish
