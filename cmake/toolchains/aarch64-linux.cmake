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

# Debian's multiarch layout: the compiler finds its own C library (/usr/aarch64-linux-gnu, from
# libc6-dev-arm64-cross); Cyclone DDS's CMake package, library and arch-specific header
# (dds/features.h) are the arm64 ones under /usr/lib/aarch64-linux-gnu and
# /usr/include/aarch64-linux-gnu, its other headers the shared ones in /usr/include.
set(EDL_TARGET_COMPILE_OPTIONS -ffp-contract=off -isystem /usr/include/aarch64-linux-gnu)
set(CycloneDDS_DIR /usr/lib/aarch64-linux-gnu/cmake/CycloneDDS CACHE PATH "arm64 Cyclone DDS")
set(MATH_LIB m CACHE STRING "math library (glibc's libm for aarch64, chosen by the driver)")
# The arm64 shared libraries' own dependencies (libiceoryx, libssl) are found at link time here.
set(EDL_TARGET_LINK_OPTIONS -Wl,-rpath-link,/usr/lib/aarch64-linux-gnu)
# Programs run under qemu-aarch64; the arm64 loader and libraries are where Debian puts them.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
