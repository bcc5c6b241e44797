# SPDX-License-Identifier: Apache-2.0
# FSW application layer (the only part of fsw/ that touches the OS): bus + partition. The
# edl-fsw executable joins it with the DDS/CAN transports (no plant, no files); the in-process
# run links this library into the edl driver.
add_library(edl_fsw_app STATIC fsw_app.c fsw_exec.c fsw_app_rt.c)
target_include_directories(edl_fsw_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_fsw_app PUBLIC edl_fsw edl_bus edl_rt)

if(EDL_WITH_DDS OR EDL_WITH_CAN)
  add_executable(edl-fsw edl_fsw_main.c)
  target_link_libraries(edl-fsw PRIVATE edl_fsw_app)
  # next to edl and edl-plant: the driver starts both from its own folder
  set_target_properties(edl-fsw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/edl)
endif()
