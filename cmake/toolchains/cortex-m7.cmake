# SPDX-License-Identifier: Apache-2.0
# Cross-build for a Cortex-M7 with a double-precision FPU (docs/embedded.md): Debian's
# arm-none-eabi-gcc (gcc-arm-none-eabi) with newlib (libnewlib-arm-none-eabi), bare metal.
# -mfpu=fpv5-d16 -mfloat-abi=hard: doubles in the FPU (the v7e-m+dp/hard multilib of newlib's
# libm); -ffp-contract=off: no fused multiply-add, the same rounding as the host's SSE2 code;
# -ffunction-sections/-fdata-sections with --gc-sections: only what is called is linked;
# -fstack-usage -fcallgraph-info=su: each object's frames and calls (.su, .ci), from which
# scripts/fsw-budget computes the worst-case stack; -g: struct sizes for the RAM budget;
# TIMING_HIST_SUB_BITS=2: the executive's nine timing histograms in 18 KiB, not 70 (rt/timing_hist.h).
# Use with -DEDL_FSW_ONLY=ON (the embedded-safe libraries) and the image of fsw/app/m7.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(EDL_TARGET m7 CACHE STRING "flight target of this build (cmake/toolchains)")

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY) # no startup code at compiler checks

# Applied by the top-level CMakeLists.txt to every target (CMAKE_C_FLAGS stays the user's).
set(EDL_TARGET_COMPILE_OPTIONS -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb
  -ffreestanding -ffp-contract=off -ffunction-sections -fdata-sections -g
  -fstack-usage -fcallgraph-info=su -DTIMING_HIST_SUB_BITS=2u)
set(EDL_TARGET_LINK_OPTIONS -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb
  -nostartfiles -Wl,--gc-sections)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
# libm by name: the compiler driver picks newlib's multilib for the flags above.
set(MATH_LIB m CACHE STRING "math library (newlib's libm, chosen by the driver)")
