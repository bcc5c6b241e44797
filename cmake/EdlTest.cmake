# SPDX-License-Identifier: Apache-2.0
# edl_unit_test(NAME SOURCES a.c b.c LIBS lib1 lib2): one cmocka executable registered with CTest.
# Tests run from the source tree root so that data/ and tests/ paths resolve; under
# EDL_SANITIZE_THREAD through tests/unit/common/no_aslr.sh.
function(edl_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} PkgConfig::CMOCKA ${MATH_LIB})
  target_compile_definitions(${name} PRIVATE EDL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/common)
  if(EDL_SANITIZE_THREAD)
    add_test(NAME ${name} COMMAND ${CMAKE_SOURCE_DIR}/tests/unit/common/no_aslr.sh
      $<TARGET_FILE:${name}> WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  else()
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data" TIMEOUT 300)
endfunction()
