# SPDX-License-Identifier: Apache-2.0
# EDL-HIL top-level build (docs/design.md §1). C11, -Wall -Wextra, Release by default. Layers,
# bottom up: fsw/lib, idl (generated messages and table blocks), rt, bus, fsw (partition, app),
# plant (models, scenario, run), tools (executables only). EDL_FSW_ONLY builds just the
# embedded-safe part (fsw/lib, the table codec, the portable executive, the FSW side of the
# lockstep protocol and the partition) with no libyaml, cJSON, threads, DDS or SocketCAN; with
# EDL_FSW_APP it adds edl-fsw (a flight computer's FSW process). The cross-builds for a Cortex-M7
# (the PIL image of fsw/app/m7) and an aarch64 Linux computer use cmake/toolchains
# (docs/embedded.md).
cmake_minimum_required(VERSION 3.20)
project(edl_hil VERSION 0.4.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release or Debug)" FORCE)
endif()

option(EDL_FSW_ONLY "Build only the embedded-safe FSW partition and what it needs" OFF)
option(EDL_FSW_APP "With EDL_FSW_ONLY: also build edl-fsw (Cyclone DDS) for a flight computer" OFF)
option(EDL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EDL_SANITIZE_THREAD "Build with ThreadSanitizer (not with EDL_SANITIZE)" OFF)
option(EDL_WITH_DDS "Build the Cyclone DDS transport (Debian: cyclonedds-dev, cyclonedds-tools)" ON)
option(EDL_WITH_CAN "Build the SocketCAN transport (Linux; Debian: libsocketcan-dev)" ON)
set(EDL_TARGET "host" CACHE STRING "flight target of this build: host, m7 or aarch64 (cmake/toolchains)")
option(EDL_BUILD_TESTS "Build the cmocka unit and integration tests" ON)
# The libFuzzer harnesses of tests/fuzz (docs/testing.md#fuzzing): clang only, every library
# instrumented for coverage with ASan+UBSan; this build has only them (no tools, other tests or
# cross-builds).
option(EDL_FUZZ "Build only the libFuzzer harnesses (tests/fuzz; CMAKE_C_COMPILER=clang)" OFF)

# -ffp-contract=off: no fused multiply-add anywhere, so that a target with FMA instructions
# rounds as the host does (ISO C mode already implies it for GCC; said here for every compiler).
add_compile_options(-Wall -Wextra -ffp-contract=off)
# A cross-build's processor flags (cmake/toolchains): on every target, whatever CMAKE_C_FLAGS says.
add_compile_options(${EDL_TARGET_COMPILE_OPTIONS})
add_link_options(${EDL_TARGET_LINK_OPTIONS})
if(EDL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EDL_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang" OR EDL_SANITIZE OR EDL_SANITIZE_THREAD OR EDL_FSW_ONLY)
    message(FATAL_ERROR "EDL_FUZZ needs CMAKE_C_COMPILER=clang (libFuzzer), without EDL_SANITIZE, "
      "EDL_SANITIZE_THREAD or EDL_FSW_ONLY")
  endif()
  # fuzzer-no-link: coverage instrumentation everywhere; the harnesses link libFuzzer's main.
  # -O1 after the build type's flags: several times the executions per second of -O0.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
  set(EDL_CROSS OFF CACHE BOOL "Cross-builds (off in a fuzz build)" FORCE)
endif()
if(EDL_SANITIZE_THREAD)
  if(EDL_SANITIZE)
    message(FATAL_ERROR "EDL_SANITIZE_THREAD and EDL_SANITIZE exclude each other")
  endif()
  # -O1 after the build type's -O flags: TSan wants light optimisation and debug information.
  add_compile_options(-fsanitize=thread -O1 -g -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# The description generator (idl/gen/edlgen.py): Python 3.11 or later, standard library only.
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter)
find_library(MATH_LIB m REQUIRED)

# The host parts of idl/, rt/ and bus/ (names, POSIX clock, bus API and backends): every build but
# the FSW-only one without the app.
if(EDL_FSW_ONLY AND NOT EDL_FSW_APP)
  set(EDL_HOST_LIBS OFF)
else()
  set(EDL_HOST_LIBS ON)
  add_compile_definitions(EDL_VERSION="${PROJECT_VERSION}")
  find_package(PkgConfig REQUIRED)
  find_package(Threads REQUIRED)
  if(EDL_WITH_DDS)
    find_package(CycloneDDS REQUIRED)
  endif()
endif()
if(NOT EDL_FSW_ONLY)
  # Where the shipped data files live; EDL_DATA_DIR in the environment overrides it at run time.
  add_compile_definitions(EDL_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
  pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
  pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
endif()

# Layers point down: a file including a header of a layer above it fails the build.
add_custom_target(check_layers ALL
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/static/check_layers.py ${CMAKE_SOURCE_DIR}
  COMMENT "Checking that every #include points down the layers (tests/static)")
# The Power-of-Ten rules a script can see in the FSW partition (docs/style.md): no goto or
# recursion, functions of at most 60 lines, no mutable file-scope variables.
add_custom_target(check_fsw_rules ALL
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/static/check_fsw_rules.py ${CMAKE_SOURCE_DIR}
  COMMENT "Checking the FSW partition against the mechanical Power-of-Ten rules (tests/static)")

add_subdirectory(fsw/lib)
add_subdirectory(idl)
add_subdirectory(rt)
add_subdirectory(bus)
add_subdirectory(fsw)
if(EDL_FSW_ONLY)
  return()
endif()
include(cmake/EdlCross.cmake)
add_subdirectory(plant)
if(EDL_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(tools)

if(EDL_BUILD_TESTS)
  enable_testing()
  pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
  include(cmake/EdlTest.cmake)
  add_subdirectory(tests)
endif()
