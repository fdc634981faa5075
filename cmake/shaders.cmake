# Shaders are compiled into the binary so `dimple` runs from any directory.
# Each stage file is expanded (#include resolved) into the build tree, checked
# by glslangValidator there, and embedded from the expanded text, so what is
# validated is exactly what the driver sees.

file(GLOB DIMPLE_SHADER_STAGES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.geom
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp)
file(GLOB DIMPLE_SHADER_INCLUDES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.h)

set(DIMPLE_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/shaders)
set(DIMPLE_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp)

add_custom_command(
  OUTPUT ${DIMPLE_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -DOUT_DIR=${DIMPLE_SHADER_OUT} -DOUT_CPP=${DIMPLE_SHADER_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${DIMPLE_SHADER_STAGES} ${DIMPLE_SHADER_INCLUDES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Expanding and embedding shaders")

set(checked_stamps)
foreach(stage ${DIMPLE_SHADER_STAGES})
  get_filename_component(name ${stage} NAME)
  set(stamp ${DIMPLE_SHADER_OUT}/${name}.checked)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${GLSLANG_VALIDATOR} --quiet ${DIMPLE_SHADER_OUT}/${name}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${DIMPLE_SHADER_CPP}
    COMMENT "glslangValidator ${name}")
  list(APPEND checked_stamps ${stamp})
endforeach()
add_custom_target(dimple_shaders_checked DEPENDS ${checked_stamps})
