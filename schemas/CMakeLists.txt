# SPDX-License-Identifier: MIT
# Compile every schemas/*.json into the binary, so one executable is the whole service.
file(GLOB AEROCALC_SCHEMA_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.json")
set(EMBEDDED "${CMAKE_CURRENT_BINARY_DIR}/embedded_schemas.cpp")
add_custom_command(
  OUTPUT "${EMBEDDED}"
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${EMBEDDED} -DSCHEMA_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P "${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake"
  DEPENDS ${AEROCALC_SCHEMA_FILES} "${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake"
  COMMENT "Embedding JSON Schemas")
add_library(aerocalc_schemas STATIC "${EMBEDDED}")
target_include_directories(aerocalc_schemas PUBLIC "${PROJECT_SOURCE_DIR}/api/include")
