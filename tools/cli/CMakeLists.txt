# SPDX-License-Identifier: Apache-2.0
# Option parsing shared by the command-line programs.
add_library(edl_cli STATIC cli_args.c cli_bus.c cli_rt.c)
target_include_directories(edl_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_cli PUBLIC edl_bus edl_rt ${MATH_LIB})
