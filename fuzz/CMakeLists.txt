# libFuzzer targets. The libraries they link are instrumented here too, or
# the fuzzer would see no coverage inside the parsers it is meant to explore.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DIMPLE_FUZZ needs clang (libFuzzer): use the 'fuzz' preset")
endif()

# Aborting on the first UB report is what turns it into a crash the fuzzer keeps.
set(DIMPLE_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(dimple_core PRIVATE -fsanitize=fuzzer-no-link ${DIMPLE_FUZZ_SANITIZERS})
# Anything else in this tree that links the instrumented core needs the runtimes.
target_link_options(dimple_core INTERFACE -fsanitize=address,undefined)

function(dimple_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${DIMPLE_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE dimple_core)
endfunction()

dimple_fuzzer(scene_fuzz)
dimple_fuzzer(png_fuzz)
dimple_fuzzer(gltf_fuzz)
# The parser alone: it only names render and app types, so the fuzzer need
# not build (or instrument) the GL layers.
dimple_fuzzer(cli_fuzz ${PROJECT_SOURCE_DIR}/src/cli/command_line.cpp ${PROJECT_SOURCE_DIR}/src/cli/option_values.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/unexpected_arguments.cpp)
target_link_libraries(cli_fuzz PRIVATE dimple_version CLI11::CLI11 PkgConfig::EPOXY)

add_custom_target(dimple_fuzzers DEPENDS scene_fuzz png_fuzz gltf_fuzz cli_fuzz)
