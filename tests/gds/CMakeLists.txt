# SPDX-License-Identifier: Apache-2.0
# The ground display's tests (label gds; docs/gds.md): the bridge on a replayed run (values,
# ranges, bad requests), the bridge on a live DDS run (WebSocket and history against the CSVs,
# byte-identical outputs with and without it; DDS domain 150), and the Open MCT page in headless
# Chromium when gds/web has its npm packages (domain 151).
if(NOT TARGET edl-gds)
  return()
endif()
add_test(NAME gds_replay
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_gds_replay.py ${CMAKE_BINARY_DIR}
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/replay)
add_test(NAME gds_live
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_gds_live.py ${CMAKE_BINARY_DIR}
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/live 150)
set_tests_properties(gds_replay gds_live PROPERTIES LABELS gds TIMEOUT 300
  ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
# The page in headless Chromium (Debian chromium, playwright-core from gds/web/node_modules,
# installed by scripts/bootstrap); screenshots in the build folder, tests/gds/page/.
find_program(EDL_NODE node)
if(EDL_NODE)
  add_test(NAME gds_page
    COMMAND ${EDL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/test_gds_page.js ${CMAKE_BINARY_DIR}
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/page 151)
  set_tests_properties(gds_page PROPERTIES LABELS gds TIMEOUT 300
    ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
endif()
