# SPDX-License-Identifier: Apache-2.0
# Flight-software partition (DESIGN §5). Everything but app/ builds with no OS, heap or stdio:
# edl_fsw is compiled with -ffreestanding-friendly flags (no libc beyond math/string).
add_subdirectory(lib)

add_library(edl_fsw STATIC
  core/fsw_config.c
  core/fsw_partition.c
  core/fsw_sequencer.c
  nav/nav.c
  guidance/guidance.c
  guidance/constant_bank/constant_bank.c
  guidance/theoretical/theoretical.c
  guidance/gravity_turn/gravity_turn.c
  guidance/hypas/hypas.c
  guidance/hypas/hypas_profile.c
  guidance/npc/npc.c
  core/fsw_config_npc.c
  control/bank_controller.c)
target_include_directories(edl_fsw PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/core
  ${CMAKE_CURRENT_SOURCE_DIR}/nav
  ${CMAKE_CURRENT_SOURCE_DIR}/guidance
  ${CMAKE_CURRENT_SOURCE_DIR}/guidance/constant_bank
  ${CMAKE_CURRENT_SOURCE_DIR}/guidance/theoretical
  ${CMAKE_CURRENT_SOURCE_DIR}/guidance/gravity_turn
  ${CMAKE_CURRENT_SOURCE_DIR}/guidance/hypas
  ${CMAKE_CURRENT_SOURCE_DIR}/guidance/npc
  ${CMAKE_CURRENT_SOURCE_DIR}/control)
target_link_libraries(edl_fsw PUBLIC edl_fswlib ${MATH_LIB})

add_subdirectory(app)
