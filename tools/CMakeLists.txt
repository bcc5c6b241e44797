# SPDX-License-Identifier: Apache-2.0
# tools/: the command-line programs only (their libraries live in the layers below).
add_subdirectory(edl)
add_subdirectory(can)
add_subdirectory(gen)
add_subdirectory(bench)
if(EDL_WITH_DDS)
  add_subdirectory(gds)
endif()
