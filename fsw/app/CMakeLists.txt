# SPDX-License-Identifier: Apache-2.0
# FSW application layer (the only part of fsw/ that touches the OS or hardware). edl_fsw_node:
# the partition behind the lockstep protocol (table, rate groups, frames), embedded-safe and in
# every build. On a Cortex-M7 (EDL_TARGET m7, cmake/toolchains/cortex-m7.cmake) m7/ links it into
# the bare-metal PIL image. Elsewhere edl_fsw_app joins it to a bus endpoint: the edl-fsw
# executable (DDS/CAN transports, no plant, no files) and the in-process run of the edl driver.
add_library(edl_fsw_node STATIC fsw_node.c fsw_exec.c)
target_include_directories(edl_fsw_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_fsw_node PUBLIC edl_fsw edl_bus_core edl_rt_core)

if(EDL_TARGET STREQUAL "m7")
  add_subdirectory(m7)
endif()
if(NOT EDL_HOST_LIBS)
  return()
endif()

if(EDL_TARGET STREQUAL "aarch64")
  # The libm probe of tests/pil (test_libm.sh) with this target's libm.
  add_executable(edl-libm-probe-aarch64 ${CMAKE_SOURCE_DIR}/tests/pil/libm_probe.c
    ${CMAKE_SOURCE_DIR}/tests/pil/libm_probe_host.c)
  target_include_directories(edl-libm-probe-aarch64 PRIVATE ${CMAKE_SOURCE_DIR}/tests/pil)
  target_link_libraries(edl-libm-probe-aarch64 PRIVATE ${MATH_LIB})
endif()

add_library(edl_fsw_app STATIC fsw_app.c fsw_app_rt.c)
target_include_directories(edl_fsw_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_fsw_app PUBLIC edl_fsw_node edl_bus edl_rt)

if(EDL_WITH_DDS OR EDL_WITH_CAN)
  add_executable(edl-fsw edl_fsw_main.c)
  target_link_libraries(edl-fsw PRIVATE edl_fsw_app)
  # next to edl and edl-plant: the driver starts both from its own folder
  set_target_properties(edl-fsw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/edl)
endif()
