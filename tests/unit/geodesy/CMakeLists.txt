# SPDX-License-Identifier: Apache-2.0
# Geodesy, frames, lookup-table and initial-state tests (fsw/lib, plant/dynamics/initial_state.c).
edl_unit_test(test_geodesy SOURCES test_geodesy.c LIBS edl_fswlib)
edl_unit_test(test_frames SOURCES test_frames.c LIBS edl_fswlib)
# initial_state.c is compiled in directly so this test does not depend on the rest of
# edl_dynamics.
edl_unit_test(test_initial_state
  SOURCES test_initial_state.c ${CMAKE_SOURCE_DIR}/plant/dynamics/initial_state.c
  LIBS edl_fswlib)
target_include_directories(test_initial_state PRIVATE ${CMAKE_SOURCE_DIR}/plant/dynamics)
edl_unit_test(test_range SOURCES test_range.c LIBS edl_fswlib)
edl_unit_test(test_lut SOURCES test_lut.c LIBS edl_fswlib)
