# SPDX-License-Identifier: Apache-2.0
add_executable(edl-bench edl_bench.c)
target_link_libraries(edl-bench PRIVATE edl_inproc_run)
add_executable(edl-aero-bench edl_aero_bench.c)
target_link_libraries(edl-aero-bench PRIVATE edl_aero)
