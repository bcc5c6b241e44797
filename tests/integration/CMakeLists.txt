# SPDX-License-Identifier: Apache-2.0
# Integration tests through the real executables (bad input, shipped scenarios + goldens,
# the IDL mirror, the two-process DDS run and its faults).
add_test(NAME integration_cli_bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_bad_input.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Every shipped scenario in process against its golden and digests, in shards so that parallel
# ctest balances them; one scenario of each guidance family over DDS against the same digests.
set(scenario_shards 2)
math(EXPR last_shard "${scenario_shards} - 1")
foreach(shard RANGE ${last_shard})
  add_test(NAME integration_scenarios_inproc_${shard}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_scenarios.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
      inproc ${shard} ${scenario_shards}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration_scenarios_inproc_${shard} PROPERTIES
    ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 600)
endforeach()
add_test(NAME integration_scenarios_dds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_scenarios.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR} dds
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Each test that may open DDS has its own domain ids (parallel ctest never mixes runs).
set_tests_properties(integration_cli_bad_input PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data;EDL_DDS_DOMAIN=40" TIMEOUT 600)
set_tests_properties(integration_scenarios_dds PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data;EDL_DDS_DOMAIN=41" TIMEOUT 600)
if(EDL_WITH_DDS)
  # Two processes over DDS: start order, killed peers, SIGTERM, two runs on one domain
  # (domains 60-65).
  add_test(NAME integration_dds_processes
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_dds_processes.sh $<TARGET_FILE_DIR:edl>
      ${CMAKE_SOURCE_DIR} 60
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration_dds_processes PROPERTIES
    ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
  # Bus fault injection on inproc and DDS, and SIGSTOP/SIGCONT pauses of either DDS process
  # (docs/faults.md; domains 70-79).
  add_test(NAME integration_faults
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.sh $<TARGET_FILE_DIR:edl>
      ${CMAKE_SOURCE_DIR} 70
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration_faults PROPERTIES
    ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
  # Record and replay (docs/recording.md): --record leaves the run unchanged, a recorded DDS
  # run replays identical (in-process and edl-fsw over DDS), a one-parameter change is reported
  # at its predicted frame, bad files exit 2 (domains 190-191).
  add_test(NAME integration_replay
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_replay.sh $<TARGET_FILE_DIR:edl> ${CMAKE_SOURCE_DIR} 190
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration_replay PROPERTIES
    ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
endif()
add_test(NAME integration_fsw_symbols
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fsw_symbols.sh $<TARGET_FILE:edl_fsw>
    $<TARGET_FILE:edl_fswlib> $<TARGET_FILE:edl_idl_core> $<TARGET_FILE:edl_rt_core>
    $<TARGET_FILE:edl_bus_core>)
add_test(NAME integration_atmos_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_atmos_cli.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_atmos_cli PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
add_test(NAME integration_entry_to_touchdown
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_entry_to_touchdown.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_entry_to_touchdown PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 600)
add_test(NAME integration_aero_gen
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_aero_gen.sh $<TARGET_FILE:edl-gen-aero> ${CMAKE_SOURCE_DIR})
add_test(NAME integration_aero_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_aero_cli.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_aero_cli PROPERTIES ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
# HYPAS aerocapture: five scenarios, their summary.json aerocapture block, the sweep script
# (integration_hypas_nominal), and each body's closed-loop corridor in each of the mean and
# +-3 sigma atmospheres (integration_hypas_<body>_<atmos>): separate entries so that parallel
# ctest balances them (about 190 s together under ASan on an idle 2-core machine, Titan's
# corridors half of it).
add_test(NAME integration_hypas_nominal
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_hypas.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR} nominal
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_hypas_nominal PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 600)
foreach(body earth venus mars neptune titan)
  foreach(atmos mean low3 high3)
    add_test(NAME integration_hypas_${body}_${atmos}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_hypas.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
        corridor ${body} ${atmos}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(integration_hypas_${body}_${atmos} PROPERTIES
      ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 600)
  endforeach()
endforeach()
# NPC precision landing, MSL-like: nominal, +-3 sigma density and +-10 % L/D, each miss within
# about twice its measured value, the density estimate at its measured k_rho.
add_test(NAME integration_npc_precision_landing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_npc_precision_landing.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_npc_precision_landing PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data;EDL_DDS_DOMAIN=43" TIMEOUT 600)
# E-guidance powered descent to the target after the NPC entry: landing accuracy, throttle
# limits, propellant bookkeeping, inproc = DDS (about 10 s).
add_test(NAME integration_powered_descent
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_powered_descent.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_powered_descent PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data;EDL_DDS_DOMAIN=49" TIMEOUT 600)
# Real-time mode end to end over DDS and inproc: timing.json, lockstep difference, --rt-strict.
add_test(NAME integration_realtime
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_realtime.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_realtime PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data;EDL_DDS_DOMAIN=42" TIMEOUT 300)
# Adding a guidance mode: a copy of the tree with tests/demo_mode/demo_bank and one line in
# fsw/modules.cmake builds and flies it (about 2 minutes: a build of its own).
if(EDL_WITH_DDS)
  add_test(NAME integration_demo_mode
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_demo_mode.sh ${CMAKE_SOURCE_DIR} 43)
  set_tests_properties(integration_demo_mode PROPERTIES LABELS demo TIMEOUT 900)
endif()
# Monte Carlo campaigns: the same trials.csv / traj.bin / campaign.json with 1 and 2 jobs,
# after kill -9 and --resume, as merged shards and over MPI; --trial K; bad input.
add_test(NAME integration_mc
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_mc.sh $<TARGET_FILE:edl>
    "$<$<TARGET_EXISTS:edl-mc>:$<TARGET_FILE:edl-mc>>" ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_mc PROPERTIES LABELS mc
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 600)
# The same campaign as a real Slurm job array (a single-node cluster of local daemons).
add_test(NAME integration_mc_slurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_mc_slurm.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_mc_slurm PROPERTIES LABELS "mc;slurm" RUN_SERIAL TRUE
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
# The aerocapture corridor in memory, each bound checked by flying edl run on both sides.
add_test(NAME integration_corridor
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_corridor.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_corridor PROPERTIES LABELS mc
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
# The shipped campaigns at 4 trials each (full size: scripts/mc-campaigns).
add_test(NAME integration_mc_campaigns
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_mc_campaigns.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_mc_campaigns PROPERTIES LABELS mc
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
# FNPAG aerocapture: the nominal Venus case (apoapsis error and dV bounds) and 10 held-out Venus
# trials of scenarios/campaigns/hypas_heldout.yaml with exact counts.
add_test(NAME integration_fnpag
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fnpag.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_fnpag PROPERTIES LABELS mc
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 600)
# Drag-modulation aerocapture: Venus and Titan captured, the jettison bookkeeping, Venus over DDS
# bit-identical, the guided capture range equal to the theoretical corridor.
add_test(NAME integration_drag_modulation
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_drag_modulation.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_drag_modulation PROPERTIES LABELS mc
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
# HYPAS on held-out cases: 20 Venus trials of scenarios/campaigns/hypas_heldout.yaml, exact counts.
add_test(NAME integration_hypas_heldout
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_hypas_heldout.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_hypas_heldout PROPERTIES LABELS mc
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
# The HTML reports of tools/plot (mc_report.py, run_report.py) on four small campaigns and three
# runs, each page loaded in headless Chromium (images decoded, console silent); label report.
add_test(NAME integration_reports
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_reports.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_reports PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" LABELS report TIMEOUT 600)
# edl size: the sizing loop on a vacuum powered descent, not closed, bad input.
add_test(NAME integration_size
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_size.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_size PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
# gravity: {model: sh}: the zonal-only coefficient files reproduce the zonal model within 1 mm
# (two Mars entries, one Earth entry), and a malformed file is refused at file:line.
add_test(NAME integration_gravity_sh
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_gravity_sh.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_gravity_sh PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)

# Scheduling: a fresh build has no CTest timing data, so parallel ctest would start the tests in
# the order above and the long ones last. COST orders them, longest first: the PIL chain (1000,
# tests/pil), vcan_can_transport (500, tests/vcan), then these with their seconds under ASan in
# the CI run of this change (2 cores, load average 6-7 from other work), then the rest (0: most
# under 20 s).
set(edl_test_costs integration_fnpag 240 integration_mc 100 integration_hypas_titan_mean 100
  integration_hypas_titan_low3 100 integration_hypas_titan_high3 100 integration_scenarios_dds 90
  integration_scenarios_inproc_0 75 integration_reports 60 integration_scenarios_inproc_1 50
  integration_drag_modulation 93 integration_hypas_mars_mean 32 integration_hypas_mars_low3 32
  integration_hypas_mars_high3 32 integration_hypas_neptune_mean 32
  integration_hypas_neptune_low3 32 integration_hypas_neptune_high3 32)
while(edl_test_costs)
  list(POP_FRONT edl_test_costs t cost)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES COST ${cost})
  endif()
endwhile()
