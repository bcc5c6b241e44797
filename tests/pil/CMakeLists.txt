# SPDX-License-Identifier: Apache-2.0
# Processor-in-the-loop tests (docs/embedded.md), label `pil`, each name saying its target (m7,
# aarch64): the cross-builds and the budgets, one short fixture of each guidance family on the
# emulated Cortex-M7 (compared with the host run: identical, or within the bounds below, each
# naming the libm functions that differ), the fault cases, and the aarch64 edl-fsw over DDS.
# The PIL runs take one core each (QEMU polls): they hold one resource lock between them, and
# the highest COST, so that in a parallel ctest (scripts/test) their chain starts first and runs
# on one core beside the other tests.
find_program(EDL_QEMU_ARM qemu-system-arm)
find_program(EDL_QEMU_A64 qemu-aarch64)
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(pil_env "EDL_DATA_DIR=${CMAKE_SOURCE_DIR}/data")

function(pil_test name)
  add_test(NAME ${name} COMMAND ${ARGN} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS pil ENVIRONMENT "${pil_env}" TIMEOUT 600
    RESOURCE_LOCK pil_cpu COST 1000)
endfunction()

if(EDL_M7_IMAGE)
  pil_test(pil_m7_cross_build ${CMAKE_CURRENT_SOURCE_DIR}/test_cross_builds.sh m7 ${EDL_M7_IMAGE})
  pil_test(pil_m7_budget ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/fsw-budget
    --build-root ${CMAKE_BINARY_DIR}/pil/budget --check)
  pil_test(pil_m7_ram_overflow ${CMAKE_CURRENT_SOURCE_DIR}/test_ram_overflow.sh ${CMAKE_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/pil/ram32)
endif()
if(EDL_M7_IMAGE AND EDL_QEMU_ARM)
  set(run_m7 ${CMAKE_CURRENT_SOURCE_DIR}/test_pil_m7.sh $<TARGET_FILE:edl>)
  pil_test(pil_m7_constant_bank ${run_m7} ${fixtures}/constant_bank_short.yaml
    ${CMAKE_BINARY_DIR}/pil/m7_constant_bank)
  pil_test(pil_m7_theoretical_gravity_turn ${run_m7} ${fixtures}/theoretical_gt_short.yaml
    ${CMAKE_BINARY_DIR}/pil/m7_theoretical_gravity_turn
    --bound miss=1e-11) # sin, cos, tan, atan2, acos (pil_m7_libm): 2.7e-12 m measured
  pil_test(pil_m7_hypas ${run_m7} ${fixtures}/hypas_short.yaml ${CMAKE_BINARY_DIR}/pil/m7_hypas)
  pil_test(pil_m7_npc ${run_m7} ${fixtures}/npc_short.yaml ${CMAKE_BINARY_DIR}/pil/m7_npc)
  pil_test(pil_m7_fnpag ${run_m7} ${fixtures}/fnpag_switch.yaml ${CMAKE_BINARY_DIR}/pil/m7_fnpag)
  # 60 cycles of drag-modulation predictions and the jettison: ~2 min of emulation (112 s wall)
  pil_test(pil_m7_drag_modulation ${run_m7} ${fixtures}/drag_modulation_short.yaml
    ${CMAKE_BINARY_DIR}/pil/m7_drag_modulation)
  # newlib's trigonometric and inverse functions, cbrt and hypot are not glibc's (1-3 ulp apart
  # on some arguments); exp, log, pow, sqrt, fmod agree bit for bit (docs/embedded.md).
  pil_test(pil_m7_libm ${CMAKE_CURRENT_SOURCE_DIR}/test_libm.sh m7 $<TARGET_FILE:libm_probe_host>
    ${CMAKE_BINARY_DIR}/cross-m7/fsw/app/m7/edl-libm-probe-m7.elf ${CMAKE_BINARY_DIR}/pil/m7_libm
    acos,asin,atan,atan2,cbrt,cos,hypot,sin,tan)
  pil_test(pil_m7_faults ${CMAKE_CURRENT_SOURCE_DIR}/test_pil_m7_faults.sh
    $<TARGET_FILE_DIR:edl> ${EDL_M7_IMAGE} ${fixtures}/constant_bank_short.yaml
    ${CMAKE_BINARY_DIR}/pil/m7_faults)
endif()
if(EDL_A64_FSW)
  pil_test(pil_aarch64_cross_build ${CMAKE_CURRENT_SOURCE_DIR}/test_cross_builds.sh aarch64
    ${EDL_A64_FSW})
endif()
if(EDL_A64_FSW AND EDL_QEMU_A64)
  # arm64 glibc's cbrt and hypot are not x86-64 glibc's (x86-64 has its own implementations).
  pil_test(pil_aarch64_libm ${CMAKE_CURRENT_SOURCE_DIR}/test_libm.sh aarch64
    $<TARGET_FILE:libm_probe_host> ${CMAKE_BINARY_DIR}/cross-aarch64/fsw/app/edl-libm-probe-aarch64
    ${CMAKE_BINARY_DIR}/pil/aarch64_libm cbrt,hypot)
endif()
if(EDL_A64_FSW AND EDL_QEMU_A64 AND EDL_WITH_DDS)
  pil_test(pil_aarch64_dds_npc ${CMAKE_CURRENT_SOURCE_DIR}/test_pil_aarch64.sh
    $<TARGET_FILE_DIR:edl> ${EDL_A64_FSW} ${CMAKE_SOURCE_DIR}/scenarios/msl_npc_precision_landing.yaml
    ${CMAKE_BINARY_DIR}/pil/aarch64_dds_npc 88
    # cbrt, hypot (pil_aarch64_libm): 1.25e-6 m, 1.26e-8 m/s and 4.9e-7 m measured, with the
    # NPC outer loop off as the reference case flies
    --bound altitude=3e-6 --bound speed=3e-8 --bound miss=1e-6)
endif()

# The instruction-count plugin of scripts/pil-cycles (a QEMU TCG plugin: host code loaded into
# QEMU, so without this build's sanitizer options).
add_library(edl_insn_count MODULE insn_count.c)
set_target_properties(edl_insn_count PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-fvisibility=hidden"
  LINK_OPTIONS "" C_VISIBILITY_PRESET hidden)

# The libm probe on the host, against the Cortex-M7 image's (fsw/app/m7/CMakeLists.txt).
add_executable(libm_probe_host libm_probe.c libm_probe_host.c)
target_link_libraries(libm_probe_host PRIVATE ${MATH_LIB})
