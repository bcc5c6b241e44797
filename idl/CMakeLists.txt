# SPDX-License-Identifier: Apache-2.0
# idl/: the message and table definitions and everything generated from them. idl/gen/edlgen.py
# reads messages.toml, fsw/core/core.toml and the module descriptions of fsw/modules.cmake and
# writes, into the build tree: the C structs and block descriptors (gen/idl), the partition's
# slot dispatch (gen/fsw), the DDS IDL, and the ICD tables (gen/docs; docs/generated/ holds the
# committed copy, checked by a test). Two libraries: edl_idl_core (the table codec, the block
# descriptors and the message field lists: embedded-safe, in the FSW-only build) and edl_idl_host
# (names, scenario keys, fsw.csv columns), edl_idl_gds (the ground display's field table), plus edl_idl (Cyclone DDS types) with DDS.
include(${CMAKE_SOURCE_DIR}/fsw/modules.cmake)
set(EDL_GEN_DIR ${CMAKE_BINARY_DIR}/gen CACHE INTERNAL "generated sources")
set(gen_args --messages ${CMAKE_CURRENT_SOURCE_DIR}/messages.toml
  --core ${CMAKE_SOURCE_DIR}/fsw/core/core.toml)
set(gen_inputs ${CMAKE_CURRENT_SOURCE_DIR}/gen/edlgen.py ${CMAKE_CURRENT_SOURCE_DIR}/messages.toml
  ${CMAKE_SOURCE_DIR}/fsw/core/core.toml)
foreach(m IN LISTS EDL_FSW_MODULES)
  list(APPEND gen_args --module ${CMAKE_SOURCE_DIR}/fsw/${m}/module.toml)
  list(APPEND gen_inputs ${CMAKE_SOURCE_DIR}/fsw/${m}/module.toml)
endforeach()
list(APPEND gen_args --idl-dir ${EDL_GEN_DIR}/idl --fsw-dir ${EDL_GEN_DIR}/fsw
  --docs-dir ${EDL_GEN_DIR}/docs)
set(gen_outputs
  ${EDL_GEN_DIR}/idl/edl_msg.h ${EDL_GEN_DIR}/idl/edl_blocks.h ${EDL_GEN_DIR}/idl/edl_table_desc.c
  ${EDL_GEN_DIR}/idl/edl_host_desc.c ${EDL_GEN_DIR}/idl/edl_msg_desc.c
  ${EDL_GEN_DIR}/idl/edl_host_ids.h ${EDL_GEN_DIR}/idl/edl.idl ${EDL_GEN_DIR}/idl/edl_dds_map.h
  ${EDL_GEN_DIR}/idl/edl_gds_desc.c ${EDL_GEN_DIR}/idl/dictionary.json
  ${EDL_GEN_DIR}/fsw/fsw_modules.h ${EDL_GEN_DIR}/fsw/fsw_modules.c
  ${EDL_GEN_DIR}/docs/icd-messages.md ${EDL_GEN_DIR}/docs/icd-blocks.md
  ${EDL_GEN_DIR}/docs/telemetry.md)
# At configure time too, so that a description error stops cmake with its message.
execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen/edlgen.py ${gen_args}
  RESULT_VARIABLE gen_rc)
if(NOT gen_rc EQUAL 0)
  message(FATAL_ERROR "idl/gen/edlgen.py failed (see above)")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${gen_inputs})
add_custom_command(OUTPUT ${gen_outputs}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen/edlgen.py ${gen_args}
  DEPENDS ${gen_inputs}
  COMMENT "Generating messages, table blocks and dispatch from the descriptions")
add_custom_target(edl_generated DEPENDS ${gen_outputs})

add_library(edl_idl_core STATIC edl_table.c ${EDL_GEN_DIR}/idl/edl_table_desc.c
  ${EDL_GEN_DIR}/idl/edl_msg_desc.c)
target_include_directories(edl_idl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${EDL_GEN_DIR}/idl)
target_link_libraries(edl_idl_core PUBLIC edl_fswlib ${MATH_LIB})
add_dependencies(edl_idl_core edl_generated)

if(EDL_HOST_LIBS)
  add_library(edl_idl_host STATIC ${EDL_GEN_DIR}/idl/edl_host_desc.c)
  target_link_libraries(edl_idl_host PUBLIC edl_idl_core)
  # The ground display's field table and dictionary (tools/gds), from the same descriptions.
  add_library(edl_idl_gds STATIC ${EDL_GEN_DIR}/idl/edl_gds_desc.c)
  target_link_libraries(edl_idl_gds PUBLIC edl_idl_core)
endif()

if(EDL_WITH_DDS AND EDL_HOST_LIBS)
  # idlc_generate gives an INTERFACE target carrying the generated .c, which every consumer
  # would compile again; it is wrapped once here in a STATIC library.
  idlc_generate(TARGET edl_idl_gen FILES ${EDL_GEN_DIR}/idl/edl.idl
    WARNINGS no-implicit-extensibility)
  add_library(edl_idl STATIC idl_anchor.c)
  target_link_libraries(edl_idl PRIVATE edl_idl_gen PUBLIC CycloneDDS::ddsc edl_idl_core)
  target_include_directories(edl_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
endif()

# docs/generated/ holds the committed copy of the ICD tables (a reader of the repository finds
# them without building); `cmake --build build --target docs` refreshes it, and the test
# docs_generated_current fails when it lags behind the descriptions.
add_custom_target(docs
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_SOURCE_DIR}/docs/generated
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${EDL_GEN_DIR}/docs/icd-messages.md
    ${EDL_GEN_DIR}/docs/icd-blocks.md ${EDL_GEN_DIR}/docs/telemetry.md
    ${CMAKE_SOURCE_DIR}/docs/generated/
  DEPENDS ${gen_outputs}
  COMMENT "Copying the generated ICD tables into docs/generated/")
