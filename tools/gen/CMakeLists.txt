# SPDX-License-Identifier: Apache-2.0
# Data-file generators. edl-gen-atmos BODY prints data/atmos/BODY_mean.txt; edl-gen-aero writes
# data/aero/*.txt (the five vehicle databases) from panel integration. Their models are in
# plant/atmos and plant/aero.
add_executable(edl-gen-atmos gen_atmos.c)
target_link_libraries(edl-gen-atmos PRIVATE edl_gen_atmos)
add_executable(edl-gen-aero gen_aero.c)
target_link_libraries(edl-gen-aero PRIVATE edl_aero_panels)
