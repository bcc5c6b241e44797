# SPDX-License-Identifier: Apache-2.0
# edl_atmos: plant atmosphere models (none, exponential, US76, tabulated mean profiles of the
# other bodies) with GRAM-style variability, perturbations, winds and auxiliary profiles.
add_library(edl_atmos STATIC atmos.c atmos_table.c atmos_us76.c atmos_profile.c atmos_var.c
  atmos_pert.c atmos_aux.c)
target_include_directories(edl_atmos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_atmos PUBLIC ${MATH_LIB})
# The mean profiles of the tabulated bodies (data/atmos/<body>_mean.txt) from their published
# checkpoints (tools/gen/gen_atmos.c writes them; tests/unit/atmos checks them byte for byte).
add_library(edl_gen_atmos STATIC atmos_profile_gen.c atmos_gen_bodies.c)
target_include_directories(edl_gen_atmos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_gen_atmos PUBLIC ${MATH_LIB})
