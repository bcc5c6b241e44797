# SPDX-License-Identifier: Apache-2.0
add_subdirectory(cli)
add_subdirectory(scenario)
add_subdirectory(edl)
add_subdirectory(can)
add_subdirectory(gen)
add_subdirectory(bench)
