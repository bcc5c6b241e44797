# SPDX-License-Identifier: Apache-2.0
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(vcan)
add_subdirectory(pil)
add_subdirectory(gds)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/static/check_layers.py
  ${CMAKE_SOURCE_DIR})
add_test(NAME fsw_rules COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/static/check_fsw_rules.py
  ${CMAKE_SOURCE_DIR})
# The committed ICD tables are those the descriptions generate (refresh: --target docs).
add_test(NAME docs_generated_current
  COMMAND ${CMAKE_COMMAND} -E compare_files ${EDL_GEN_DIR}/docs/icd-blocks.md
    ${CMAKE_SOURCE_DIR}/docs/generated/icd-blocks.md)
add_test(NAME docs_generated_messages_current
  COMMAND ${CMAKE_COMMAND} -E compare_files ${EDL_GEN_DIR}/docs/icd-messages.md
    ${CMAKE_SOURCE_DIR}/docs/generated/icd-messages.md)
add_test(NAME docs_generated_telemetry_current
  COMMAND ${CMAKE_COMMAND} -E compare_files ${EDL_GEN_DIR}/docs/telemetry.md
    ${CMAKE_SOURCE_DIR}/docs/generated/telemetry.md)
