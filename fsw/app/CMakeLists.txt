# SPDX-License-Identifier: Apache-2.0
# FSW application layer: bus + partition. The edl-fsw executable joins it with the DDS/CAN
# transports; the in-process run links this library into the edl driver.
add_library(edl_fsw_app STATIC fsw_app.c fsw_exec.c fsw_app_rt.c)
target_include_directories(edl_fsw_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_fsw_app PUBLIC edl_fsw edl_bus edl_rt)
