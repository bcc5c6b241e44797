# SPDX-License-Identifier: Apache-2.0
# Shared embedded-safe math library (vectors, byte codec, CRC-32, geodesy, frames, orbit
# elements); linked by the FSW partition and by the plant (DESIGN §1).
add_library(edl_fswlib STATIC geodesy.c frames.c crc32.c orbit.c range.c)
target_include_directories(edl_fswlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edl_fswlib PUBLIC ${MATH_LIB})
