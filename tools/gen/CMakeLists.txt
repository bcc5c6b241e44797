# SPDX-License-Identifier: Apache-2.0
# Data-file generators. edl-gen-atmos BODY prints data/atmos/BODY_mean.txt.
add_library(edl_gen_atmos STATIC atmos_profile_gen.c atmos_gen_bodies.c)
target_include_directories(edl_gen_atmos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_gen_atmos PUBLIC ${MATH_LIB})
add_executable(edl-gen-atmos gen_atmos.c)
target_link_libraries(edl-gen-atmos PRIVATE edl_gen_atmos)
# edl-gen-aero writes data/aero/*.txt (the five vehicle databases) from panel integration.
add_library(edl_aero_panels STATIC aero_panels.c)
target_include_directories(edl_aero_panels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_aero_panels PUBLIC ${MATH_LIB})
add_executable(edl-gen-aero gen_aero.c)
target_link_libraries(edl-gen-aero PRIVATE edl_aero_panels)
