# SPDX-License-Identifier: Apache-2.0
# Scenario loader tests: good/ files load with the right SI values, bad/ files give their
# exact first message (bad/EXPECTED.txt is the same list for the CLI test), CRC-32 check value.
edl_unit_test(test_scenario
  SOURCES test_scenario.c
  LIBS edl_scenario)
target_include_directories(test_scenario PRIVATE ${PROJECT_SOURCE_DIR}/fsw/lib)
edl_unit_test(test_scenario_gnc SOURCES test_scenario_gnc.c LIBS edl_scenario)
edl_unit_test(test_scenario_aero SOURCES test_scenario_aero.c LIBS edl_scenario)
edl_unit_test(test_scenario_npc SOURCES test_scenario_npc.c LIBS edl_scenario)
edl_unit_test(test_scenario_source SOURCES test_scenario_source.c LIBS edl_scenario)
