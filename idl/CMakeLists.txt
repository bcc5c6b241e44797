# SPDX-License-Identifier: Apache-2.0
# idl/: the bus messages (edl.idl), compiled by Cyclone DDS idlc into C types and topic
# descriptors. idlc_generate gives an INTERFACE target carrying the generated .c, which every
# consumer would compile again; it is wrapped once here in a STATIC library.
idlc_generate(TARGET edl_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/edl.idl
  WARNINGS no-implicit-extensibility)
add_library(edl_idl STATIC idl_anchor.c)
target_link_libraries(edl_idl PRIVATE edl_idl_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(edl_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
