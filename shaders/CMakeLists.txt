# Every GLSL file here is embedded into svs_shaders at build time; editing a
# shader re-runs the embed step.
file(GLOB_RECURSE SVS_SHADER_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  *.vert *.frag *.glsl)
list(SORT SVS_SHADER_FILES)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
list(TRANSFORM SVS_SHADER_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE shader_paths)
add_custom_command(OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${generated}
          "-DFILES=${SVS_SHADER_FILES}" -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${shader_paths} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding ${CMAKE_CURRENT_SOURCE_DIR}/*.vert|frag|glsl"
  VERBATIM)
add_library(svs_shaders ${generated})
add_library(svs::shaders ALIAS svs_shaders)
target_include_directories(svs_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(svs_shaders PUBLIC cxx_std_20)
