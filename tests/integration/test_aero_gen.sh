#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The shipped aerodynamic databases (data/aero/*.txt) are exactly what the in-repo generator
# (tools/gen/gen_aero.c) writes: regenerate into a temporary folder and compare byte for byte.
# usage: test_aero_gen.sh EDL_GEN_AERO SOURCE_DIR
set -u
gen=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$gen" "$work" || { echo "FAIL: edl-gen-aero exited $?"; exit 1; }
status=0
for f in mer genesis microprobe ellipsled hiad; do
  if ! cmp -s "$work/$f.txt" "$src/data/aero/$f.txt"; then
    echo "FAIL: data/aero/$f.txt differs from the generator output:"
    diff "$work/$f.txt" "$src/data/aero/$f.txt" | head -5
    status=1
  fi
done
extra=$(ls "$src/data/aero" | grep -v -x -E '(mer|genesis|microprobe|ellipsled|hiad)\.txt')
[ -z "$extra" ] || { echo "FAIL: files in data/aero not made by the generator: $extra"; status=1; }
[ $status -eq 0 ] && echo "5 databases equal the generator output"
exit $status
