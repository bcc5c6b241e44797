# SPDX-License-Identifier: Apache-2.0
add_library(edl_inproc_run STATIC inproc_run.c)
target_include_directories(edl_inproc_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_inproc_run PUBLIC edl_plant_app edl_fsw_app)

add_executable(edl edl_main.c edl_aero.c)
target_link_libraries(edl PRIVATE edl_inproc_run)
