# SPDX-License-Identifier: Apache-2.0
edl_unit_test(test_plant_failure
  SOURCES test_plant_failure.c
  LIBS edl_plant_run edl_fsw_app)
target_compile_definitions(test_plant_failure PRIVATE _POSIX_C_SOURCE=200809L)
