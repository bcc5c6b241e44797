# SPDX-License-Identifier: Apache-2.0
# The cross-builds of a host build (docs/embedded.md), each a separate CMake build of this source
# tree with its toolchain file (cmake/toolchains), FSW-only and -Werror, built with the host's
# `all` when its compiler is installed:
#   cross-m7       Cortex-M7 (arm-none-eabi-gcc): the bare-metal PIL image edl-fsw-m7.elf and
#                  its link map, for `edl run --transport pil-m7` and the pil tests;
#   cross-aarch64  aarch64 Linux (aarch64-linux-gnu-gcc, arm64 Cyclone DDS): edl-fsw for a flight
#                  computer, run under qemu-aarch64.
# EDL_M7_IMAGE and EDL_A64_FSW name what they build ("" when the compiler is missing).
include(ExternalProject)
option(EDL_CROSS "Cross-build the Cortex-M7 PIL image and the aarch64 edl-fsw (when installed)" ON)
set(EDL_M7_IMAGE "")
set(EDL_A64_FSW "")
if(NOT EDL_CROSS)
  return()
endif()

set(cross_args -DEDL_FSW_ONLY=ON -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS=-Werror)
find_program(EDL_ARM_GCC arm-none-eabi-gcc)
if(EDL_ARM_GCC)
  ExternalProject_Add(cross_m7
    SOURCE_DIR ${CMAKE_SOURCE_DIR}
    BINARY_DIR ${CMAKE_BINARY_DIR}/cross-m7
    CMAKE_ARGS ${cross_args}
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/cmake/toolchains/cortex-m7.cmake
    BUILD_ALWAYS ON
    INSTALL_COMMAND "")
  set(EDL_M7_IMAGE ${CMAKE_BINARY_DIR}/cross-m7/fsw/app/m7/edl-fsw-m7.elf)
endif()
find_program(EDL_A64_GCC aarch64-linux-gnu-gcc)
if(EDL_A64_GCC AND EXISTS /usr/lib/aarch64-linux-gnu/cmake/CycloneDDS)
  ExternalProject_Add(cross_aarch64
    SOURCE_DIR ${CMAKE_SOURCE_DIR}
    BINARY_DIR ${CMAKE_BINARY_DIR}/cross-aarch64
    CMAKE_ARGS ${cross_args} -DEDL_FSW_APP=ON -DEDL_WITH_CAN=OFF
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/cmake/toolchains/aarch64-linux.cmake
    BUILD_ALWAYS ON
    INSTALL_COMMAND "")
  set(EDL_A64_FSW ${CMAKE_BINARY_DIR}/cross-aarch64/tools/edl/edl-fsw)
endif()
