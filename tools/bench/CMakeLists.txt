# SPDX-License-Identifier: Apache-2.0
add_executable(edl-bench edl_bench.c)
target_link_libraries(edl-bench PRIVATE edl_plant_run)
if(EDL_WITH_CAN)
  # The raw SocketCAN round trip of a Sensors/Commands-sized exchange (run inside the vcan VM).
  add_executable(edl-can-pingpong can_pingpong.c)
  target_link_libraries(edl-can-pingpong PRIVATE edl_bus edl_rt)
endif()
# edl-atmos-bench: ns per atmosphere evaluation per body (mean, perturbed, perturbation step).
add_executable(edl-atmos-bench atmos_bench.c)
target_link_libraries(edl-atmos-bench PRIVATE edl_atmos)
add_executable(edl-aero-bench edl_aero_bench.c)
target_link_libraries(edl-aero-bench PRIVATE edl_aero)
# edl-bench-timing: the FSW base-frame loop on the rt/ executive against cyclictest (rt-tests).
add_executable(edl-bench-timing timing_bench.c)
target_link_libraries(edl-bench-timing PRIVATE edl_plant_run edl_rt)
# edl-mc-bench: Monte Carlo trial cost on one core, runner scaling with 1 and 2 jobs, memory.
add_executable(edl-mc-bench mc_bench.c)
target_link_libraries(edl-mc-bench PRIVATE edl_mc)
# edl-gravity-bench: ns per spherical-harmonic gravity evaluation at degree 4, 8, 20 and 40.
add_executable(edl-gravity-bench gravity_bench.c)
target_link_libraries(edl-gravity-bench PRIVATE edl_gravity)
# edl-nav-bench: ns per frame of the FSW strapdown and navigation EKF, and per radar beam update.
add_executable(edl-nav-bench nav_bench.c)
target_link_libraries(edl-nav-bench PRIVATE edl_fsw edl_planet)
# edl-fnpag-bench: us per FNPAG prediction, RK4 steps, apoapsis error against a finer step.
add_executable(edl-fnpag-bench fnpag_bench.c)
target_link_libraries(edl-fnpag-bench PRIVATE edl_plant_run)
