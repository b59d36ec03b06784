# Shaders are .glsl files embedded into the binary at build time (render/ShaderSources.h).
# Setting PHASECAST_SHADER_DIR at run time reads them from disk instead, for development.
file(GLOB_RECURSE PHASECAST_SHADER_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
set(PHASECAST_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp CACHE INTERNAL "")
list(TRANSFORM PHASECAST_SHADER_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE shader_paths)
add_custom_command(
  OUTPUT ${PHASECAST_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PHASECAST_EMBEDDED_SHADERS} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${PHASECAST_SHADER_FILES}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${shader_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)
add_custom_target(phasecast_shaders DEPENDS ${PHASECAST_EMBEDDED_SHADERS})
