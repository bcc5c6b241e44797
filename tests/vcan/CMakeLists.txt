# SPDX-License-Identifier: Apache-2.0
# SocketCAN tests on virtual CAN buses (vcan0, vcan1). run_in_vm.sh boots the Debian kernel with
# its CAN modules under QEMU (this machine's kernel has no CAN) and runs a POSIX-sh guest script
# there, or natively where the host kernel has vcan. See README.md in this folder.
set(EDL_VCAN_RUNNER ${CMAKE_CURRENT_SOURCE_DIR}/run_in_vm.sh)

# edl_vcan_test(NAME name GUEST_SCRIPT file [BINS file...] [FILES path...] [ARGS arg...]
#               [ENV NAME=VALUE...] [OUT_DIR dir] [TIMEOUT s] [MEM mb] [SMP n])
# Registers CTest test `name` (label vcan): GUEST_SCRIPT runs in the VM (or natively, if the
# host has vcan) with the BINS (e.g. $<TARGET_FILE:edl>, copied with their shared libraries),
# FILES (plain files/folders) at their host paths, the source tree's scenarios/ data/ tests/
# read-only at their host paths, ARGS as its arguments and the source tree as working directory.
# OUT_DIR receives what the script writes to $EDL_VCAN_OUT. TIMEOUT (default 240 s) is the
# CTest limit; the VM gets 20 s less so that the harness, not CTest, reports a hang.
# ENV entries are set for the guest script (in the VM it sees only the documented variables,
# ASAN_OPTIONS/UBSAN_OPTIONS from the host, and these).
function(edl_vcan_test)
  cmake_parse_arguments(V "" "NAME;GUEST_SCRIPT;OUT_DIR;TIMEOUT;MEM;SMP" "BINS;FILES;ARGS;ENV"
    ${ARGN})
  if(NOT V_NAME OR NOT V_GUEST_SCRIPT)
    message(FATAL_ERROR "edl_vcan_test: NAME and GUEST_SCRIPT are required")
  endif()
  if(NOT V_TIMEOUT)
    set(V_TIMEOUT 240)
  endif()
  math(EXPR vm_timeout "${V_TIMEOUT} - 20")
  set(cmd ${EDL_VCAN_RUNNER} --src ${CMAKE_SOURCE_DIR} --guest-script ${V_GUEST_SCRIPT}
    --timeout ${vm_timeout} --host-native)
  foreach(b IN LISTS V_BINS)
    list(APPEND cmd --bin ${b})
  endforeach()
  foreach(f IN LISTS V_FILES)
    list(APPEND cmd --file ${f})
  endforeach()
  foreach(e IN LISTS V_ENV)
    list(APPEND cmd --env ${e})
  endforeach()
  if(V_OUT_DIR)
    list(APPEND cmd --out ${V_OUT_DIR})
  endif()
  if(V_MEM)
    list(APPEND cmd --mem ${V_MEM})
  endif()
  if(V_SMP)
    list(APPEND cmd --smp ${V_SMP})
  endif()
  if(V_ARGS)
    list(APPEND cmd -- ${V_ARGS})
  endif()
  add_test(NAME ${V_NAME} COMMAND ${cmd} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # The extracted kernel (see README.md) is cached in the build tree.
  set_tests_properties(${V_NAME} PROPERTIES LABELS vcan TIMEOUT ${V_TIMEOUT}
    ENVIRONMENT "EDL_VCAN_CACHE=${CMAKE_BINARY_DIR}/vcan-cache")
endfunction()

# The harness itself: CAN raw sockets, CAN FD, separate buses, candump/canplayer record/replay.
edl_vcan_test(NAME vcan_smoke GUEST_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/guest_smoke.sh)

# The CAN transport (issue 4) inside the VM: CAN FD and classic runs bit-identical to inproc,
# injected bad frames rejected and counted, a killed FSW, candump log replay, benchmark figures.
if(EDL_WITH_CAN)
  edl_vcan_test(NAME vcan_can_transport GUEST_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/guest_can.sh
    BINS $<TARGET_FILE:edl> $<TARGET_FILE:edl-plant> $<TARGET_FILE:edl-fsw>
         $<TARGET_FILE:edl-candecode> $<TARGET_FILE:edl-can-pingpong>
    ARGS ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:edl> $<TARGET_FILE:edl-candecode>
         $<TARGET_FILE:edl-can-pingpong>
    TIMEOUT 600)
  # the longest test but the PIL chain (about 240 s in CI, the guest under TCG): started first
  set_tests_properties(vcan_can_transport PROPERTIES COST 500)
endif()

# Bus fault injection over CAN FD inside the VM (docs/faults.md), one run: recoverable faults
# (outputs byte-identical to the clean run's rows, inproc's fault counts, the corrupted transfer
# rejected by the FSW's CRC-32) then an unrecoverable drop ending the run cleanly; and a killed
# plant ending the FSW cleanly.
if(EDL_WITH_CAN)
  edl_vcan_test(NAME vcan_faults GUEST_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/guest_faults.sh
    BINS $<TARGET_FILE:edl> $<TARGET_FILE:edl-plant> $<TARGET_FILE:edl-fsw>
    ARGS ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:edl>
    TIMEOUT 600)
endif()
