# SPDX-License-Identifier: Apache-2.0
# The flight-software partition (docs/design.md §5): core (partition, nav: perfect navigation,
# the strapdown and the navigation EKF of docs/navigation.md), the modules of
# fsw/modules.cmake (every .c of each module folder) and the slot dispatch generated from them.
# Everything but app/ builds with no OS, heap or stdio. fsw/lib is added by the top level (the
# layers below use it).
include(${CMAKE_CURRENT_SOURCE_DIR}/modules.cmake)
set(module_sources)
set(module_dirs)
foreach(m IN LISTS EDL_FSW_MODULES)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.c)
  list(APPEND module_sources ${srcs})
  list(APPEND module_dirs ${CMAKE_CURRENT_SOURCE_DIR}/${m})
endforeach()

add_library(edl_fsw STATIC
  core/fsw_partition.c
  nav/nav.c
  nav/strapdown.c
  nav/ekf.c
  nav/beam_check.c
  control/bank_controller.c
  ${module_sources}
  ${EDL_GEN_DIR}/fsw/fsw_modules.c)
target_include_directories(edl_fsw PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/core
  ${CMAKE_CURRENT_SOURCE_DIR}/nav
  ${CMAKE_CURRENT_SOURCE_DIR}/control
  ${module_dirs}
  ${EDL_GEN_DIR}/fsw)
target_link_libraries(edl_fsw PUBLIC edl_idl_core edl_fswlib ${MATH_LIB})
add_dependencies(edl_fsw edl_generated)

add_subdirectory(app)
