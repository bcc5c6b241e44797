# SPDX-License-Identifier: Apache-2.0
add_executable(edl-bench edl_bench.c)
target_link_libraries(edl-bench PRIVATE edl_run_common)
