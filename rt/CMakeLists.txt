# SPDX-License-Identifier: Apache-2.0
# rt/: timing statistics, clocks (sim and monotonic), the rate-group executive and RT knobs.
add_library(edl_rt STATIC timing_hist.c rt_clock.c rt_exec.c rt_knobs.c rt_report.c)
target_include_directories(edl_rt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_rt PUBLIC ${MATH_LIB})
