# SPDX-License-Identifier: Apache-2.0
add_executable(edl-bench edl_bench.c)
target_link_libraries(edl-bench PRIVATE edl_inproc_run)
# edl-atmos-bench: ns per atmosphere evaluation per body (mean, perturbed, perturbation step).
add_executable(edl-atmos-bench atmos_bench.c)
target_link_libraries(edl-atmos-bench PRIVATE edl_atmos)
