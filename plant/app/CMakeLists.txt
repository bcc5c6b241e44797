# SPDX-License-Identifier: Apache-2.0
# Plant application: set-up from a scenario, lockstep run loop, outputs. The edl driver links
# it for in-process runs; the edl-plant executable adds the DDS/CAN transports.
add_library(edl_plant_app STATIC plant_setup.c plant_run.c run_output.c run_summary.c run_aero_output.c
  plant_setup_npc.c)
target_include_directories(edl_plant_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_plant_app PUBLIC edl_dynamics edl_scenario edl_bus edl_fsw edl_rt
  PkgConfig::CJSON)
