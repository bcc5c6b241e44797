# SPDX-License-Identifier: Apache-2.0
# Data-file generators. edl-gen-mars-atmos prints data/atmos/mars_mean.txt.
add_executable(edl-gen-mars-atmos gen_mars_atmos.c mars_atmos_profile.c)
target_link_libraries(edl-gen-mars-atmos PRIVATE ${MATH_LIB})
# edl-gen-aero writes data/aero/*.txt (the five vehicle databases) from panel integration.
add_library(edl_aero_panels STATIC aero_panels.c)
target_include_directories(edl_aero_panels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_aero_panels PUBLIC ${MATH_LIB})
add_executable(edl-gen-aero gen_aero.c)
target_link_libraries(edl-gen-aero PRIVATE edl_aero_panels)
