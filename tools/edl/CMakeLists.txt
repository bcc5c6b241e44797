# SPDX-License-Identifier: Apache-2.0
# The command-line programs: edl (driver), edl-plant and edl-fsw (the two processes of a
# DDS run). All three land in this build folder: edl starts the other two from its own.
add_library(edl_run_common STATIC run_common.c inproc_run.c run_realtime.c)
target_include_directories(edl_run_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_run_common PUBLIC edl_plant_app edl_fsw_app edl_cli PkgConfig::CJSON Threads::Threads)

add_executable(edl edl_main.c edl_atmos.c edl_aero.c two_process_run.c)
target_link_libraries(edl PRIVATE edl_run_common edl_cli)

if(EDL_WITH_DDS OR EDL_WITH_CAN)
  add_executable(edl-plant edl_plant_main.c)
  target_link_libraries(edl-plant PRIVATE edl_run_common edl_cli)
  # The FSW process links the partition, its app layer and the bus: no plant, no files.
  add_executable(edl-fsw ${CMAKE_SOURCE_DIR}/fsw/app/edl_fsw_main.c)
  target_link_libraries(edl-fsw PRIVATE edl_fsw_app edl_cli)
  add_dependencies(edl edl-plant edl-fsw)
endif()
