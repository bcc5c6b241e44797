# SPDX-License-Identifier: Apache-2.0
# rt/: timing statistics (and, with the real-time issue, clocks, executive and RT knobs).
add_library(edl_rt STATIC timing_hist.c)
target_include_directories(edl_rt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_rt PUBLIC ${MATH_LIB})
