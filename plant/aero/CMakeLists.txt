# SPDX-License-Identifier: Apache-2.0
add_library(edl_aero STATIC aero.c aero_db.c)
target_include_directories(edl_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_aero PUBLIC ${MATH_LIB})
