# SPDX-License-Identifier: Apache-2.0
# Data-file generators. edl-gen-atmos BODY prints data/atmos/BODY_mean.txt.
add_library(edl_gen_atmos STATIC atmos_profile_gen.c atmos_gen_bodies.c)
target_include_directories(edl_gen_atmos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_gen_atmos PUBLIC ${MATH_LIB})
add_executable(edl-gen-atmos gen_atmos.c)
target_link_libraries(edl-gen-atmos PRIVATE edl_gen_atmos)
