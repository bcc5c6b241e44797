# SPDX-License-Identifier: Apache-2.0
# rt/: time and scheduling. edl_rt_core is portable (no OS; in the FSW-only build): timing
# statistics, the sim clock and the rate-group executive. edl_rt adds the POSIX parts: the
# monotonic clock, RT knobs, host facts for timing reports and the command-line options of both.
add_library(edl_rt_core STATIC timing_hist.c rt_clock.c rt_exec.c)
target_include_directories(edl_rt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_rt_core PUBLIC ${MATH_LIB})

if(EDL_HOST_LIBS)
  add_library(edl_rt STATIC rt_clock_posix.c rt_knobs.c rt_report.c cli_args.c cli_rt.c)
  target_link_libraries(edl_rt PUBLIC edl_rt_core)
endif()
