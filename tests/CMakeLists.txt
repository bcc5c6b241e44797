# SPDX-License-Identifier: Apache-2.0
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(vcan)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/layering/check_layers.py
  ${CMAKE_SOURCE_DIR})
