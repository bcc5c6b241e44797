# SPDX-License-Identifier: Apache-2.0
# edl_scenario: scenario YAML loader (DESIGN §8), host side, libyaml document API.
add_library(edl_scenario STATIC scenario_load.c scenario_yaml.c scenario_atmos.c scenario_gnc.c
  scenario_aero.c scenario_hypas.c scenario_npc.c)
target_include_directories(edl_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_scenario PUBLIC PkgConfig::YAML edl_fswlib edl_trim ${MATH_LIB})
