# SPDX-License-Identifier: Apache-2.0
# Cross-build for an aarch64 Linux flight computer (docs/embedded.md): Debian's
# aarch64-linux-gnu-gcc (gcc-aarch64-linux-gnu) against Debian's arm64 multiarch libraries
# (dpkg --add-architecture arm64; cyclonedds-dev:arm64, which brings libddsc0debian:arm64). Use
# with -DEDL_FSW_ONLY=ON -DEDL_FSW_APP=ON -DEDL_WITH_CAN=OFF: the partition libraries and edl-fsw
# over Cyclone DDS, run under qemu-aarch64 (qemu-user) against the host's plant.
# -ffp-contract=off: no fused multiply-add (aarch64 has FMADD, which GCC would otherwise use),
# the same rounding as the host.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(EDL_TARGET aarch64 CACHE STRING "flight target of this build (cmake/toolchains)")

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(EDL_TARGET_COMPILE_OPTIONS -ffp-contract=off) # applied by the top-level CMakeLists.txt

# Debian's multiarch layout: arm64 libraries and their CMake packages under
# /usr/lib/aarch64-linux-gnu, headers under /usr/include (+ /usr/include/aarch64-linux-gnu).
set(CMAKE_FIND_ROOT_PATH /usr/lib/aarch64-linux-gnu /usr)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_PREFIX_PATH /usr/lib/aarch64-linux-gnu/cmake)
# Programs run under qemu-aarch64 with the arm64 loader and libraries where Debian puts them.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
