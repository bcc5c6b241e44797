# SPDX-License-Identifier: Apache-2.0
# Integration tests through the real edl executable (bad input, shipped scenarios + goldens).
add_test(NAME integration_cli_bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_bad_input.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME integration_scenarios
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_scenarios.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_cli_bad_input integration_scenarios PROPERTIES
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 600)
add_test(NAME integration_fsw_symbols
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_fsw_symbols.sh $<TARGET_FILE:edl_fsw> $<TARGET_FILE:edl_fswlib>)
add_test(NAME integration_aero_gen
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_aero_gen.sh $<TARGET_FILE:edl-gen-aero> ${CMAKE_SOURCE_DIR})
add_test(NAME integration_aero_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_aero_cli.sh $<TARGET_FILE:edl> ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(integration_aero_cli PROPERTIES ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
