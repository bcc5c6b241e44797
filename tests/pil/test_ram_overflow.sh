#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A table and partition state too large for the target's RAM are refused at build time: the
# Cortex-M7 image built for a 32 KiB target (EDL_M7_RAM_KIB=32; the shipped module list needs
# about 47 KiB of static RAM and 16 KiB of stack) must fail to link, saying the RAM region
# overflowed and by how much.
# usage: test_ram_overflow.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
rm -rf "$build"
cmake -S "$src" -B "$build" -DCMAKE_TOOLCHAIN_FILE="$src/cmake/toolchains/cortex-m7.cmake" \
  -DEDL_FSW_ONLY=ON -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS=-Werror -DEDL_M7_RAM_KIB=32 >/dev/null
if cmake --build "$build" -j2 --target edl-fsw-m7 >"$build/build.log" 2>&1; then
  echo "FAIL: an image that does not fit a 32 KiB target linked"
  exit 1
fi
grep -E "region .RAM. overflowed|will not fit in region .RAM." "$build/build.log" ||
  { cat "$build/build.log"; echo "FAIL: the build failed without naming the RAM region"; exit 1; }
echo "ram: refused at link time for a 32 KiB target"
