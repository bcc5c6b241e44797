# SPDX-License-Identifier: Apache-2.0
add_library(edl_aero STATIC aero.c aero_db.c)
target_include_directories(edl_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_aero PUBLIC ${MATH_LIB})
# The panel integration the five vehicle databases of data/aero/ are generated from
# (tools/gen/gen_aero.c writes them; tests/unit/aero checks them).
add_library(edl_aero_panels STATIC aero_panels.c)
target_include_directories(edl_aero_panels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_aero_panels PUBLIC ${MATH_LIB})
