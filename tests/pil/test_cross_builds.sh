#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The cross-builds (cmake/EdlCross.cmake, built -Werror): the Cortex-M7 image links no heap, no
# stdio, no file or system-call symbols and its link map is kept; the aarch64 edl-fsw is an
# aarch64 executable that needs Debian's arm64 Cyclone DDS.
# usage: test_cross_builds.sh m7 IMAGE | aarch64 EDL_FSW
set -euo pipefail
case $1 in
m7)
  image=$2
  test -f "${image%.elf}.map" || { echo "FAIL: no link map next to $image"; exit 1; }
  bad=$(arm-none-eabi-nm "$image" | awk '{print $NF}' |
    grep -E '^_?(malloc|calloc|realloc|free|printf|fprintf|sprintf|snprintf|vfprintf|puts|fputs|putchar|fopen|fclose|fread|fwrite|fflush|_sbrk|_write|_read|_open|_close|_lseek|_fstat|_isatty)(_r)?$' || true)
  if [ -n "$bad" ]; then
    echo "FAIL: the Cortex-M7 image links: $bad"
    exit 1
  fi
  arm-none-eabi-size "$image"
  echo "m7: no heap, stdio or file symbols in $(arm-none-eabi-nm "$image" | wc -l) symbols; map kept"
  ;;
aarch64)
  fsw=$2
  file "$fsw" | grep -q 'ARM aarch64' || { echo "FAIL: $fsw is not an aarch64 executable"; exit 1; }
  aarch64-linux-gnu-readelf -d "$fsw" | grep -q 'libddsc.so' ||
    { echo "FAIL: $fsw does not link Cyclone DDS"; exit 1; }
  echo "aarch64: $(file -b "$fsw" | cut -d, -f1-2); needs $(aarch64-linux-gnu-readelf -d "$fsw" | grep -o 'libddsc[^]]*')"
  ;;
*)
  echo "usage: test_cross_builds.sh m7 IMAGE | aarch64 EDL_FSW"
  exit 2
  ;;
esac
