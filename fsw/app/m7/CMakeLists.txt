# SPDX-License-Identifier: Apache-2.0
# The bare-metal Cortex-M7 PIL image (docs/embedded.md) for QEMU's mps2-an500: start-up code, the
# linker script of the target's budgets (m7.ld), UART, timer and console drivers, semihosting
# exit, and the main loop serving the FSW node over the serial line in SLCAN. Built only with
# cmake/toolchains/cortex-m7.cmake. The link map is kept next to the image (edl-fsw-m7.map).
set(EDL_M7_RAM_KIB 256 CACHE STRING "RAM of the Cortex-M7 target (KiB): .data, .bss and the stack")
set(EDL_M7_STACK_KIB 16 CACHE STRING "stack reserved at the top of the target's RAM (KiB)")
math(EXPR ram_bytes "${EDL_M7_RAM_KIB} * 1024")
math(EXPR stack_bytes "${EDL_M7_STACK_KIB} * 1024")

add_executable(edl-fsw-m7 m7_startup.c m7_main.c m7_uart.c m7_timer.c m7_console.c m7_semihost.c)
set_target_properties(edl-fsw-m7 PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/m7.ld)
target_link_libraries(edl-fsw-m7 PRIVATE edl_fsw_node)
target_link_options(edl-fsw-m7 PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/m7.ld
  -Wl,--defsym=EDL_RAM_BYTES=${ram_bytes} -Wl,--defsym=EDL_STACK_BYTES=${stack_bytes}
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/edl-fsw-m7.map -Wl,--print-memory-usage)

# The libm probe of tests/pil (test_libm.sh): this start-up code and console with newlib's
# libm, to name the functions whose results differ from the host's.
add_executable(edl-libm-probe-m7 m7_startup.c m7_uart.c m7_console.c m7_semihost.c
  ${CMAKE_SOURCE_DIR}/tests/pil/libm_probe.c ${CMAKE_SOURCE_DIR}/tests/pil/libm_probe_m7.c)
set_target_properties(edl-libm-probe-m7 PROPERTIES SUFFIX ".elf")
target_include_directories(edl-libm-probe-m7 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/tests/pil)
target_link_libraries(edl-libm-probe-m7 PRIVATE ${MATH_LIB})
target_link_options(edl-libm-probe-m7 PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/m7.ld
  -Wl,--defsym=EDL_RAM_BYTES=${ram_bytes} -Wl,--defsym=EDL_STACK_BYTES=${stack_bytes})
