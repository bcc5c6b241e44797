# SPDX-License-Identifier: Apache-2.0
# Aerodynamic trim in angle of attack and sideslip (report §5.4.2) over the vehicle databases.
add_library(edl_trim STATIC aero_trim.c)
target_include_directories(edl_trim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_trim PUBLIC edl_aero ${MATH_LIB})
