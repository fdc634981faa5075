include(GoogleTest)

# Shared test code: the reference ray tracer, image comparison, temp dirs.
file(GLOB SUPPORT_SOURCES CONFIGURE_DEPENDS support/*.cpp)
add_library(dimple_test_support STATIC ${SUPPORT_SOURCES})
target_include_directories(dimple_test_support PUBLIC .)
# FFmpeg: decoding the clips dimple writes, as a player would (support/decoded_video.h).
target_link_libraries(dimple_test_support PUBLIC dimple_core GTest::gtest PRIVATE PkgConfig::FFMPEG)
# support/source_tree.h: where the README, scenes and scripts the tests
# hold to the program are (on this one file, so that moving the tree rebuilds
# only it).
set_source_files_properties(support/source_tree.cpp PROPERTIES
  COMPILE_DEFINITIONS DIMPLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Pure CPU logic (dimple_cli and dimple_app for their parsers and policies; no GL is called).
file(GLOB CPU_TESTS CONFIGURE_DEPENDS *_test.cpp)
add_executable(dimple_tests ${CPU_TESTS})
target_link_libraries(dimple_tests PRIVATE dimple_test_support dimple_cli GTest::gtest_main)
gtest_discover_tests(dimple_tests DISCOVERY_TIMEOUT 60)

# Needs the headless EGL context (Mesa llvmpipe in CI).
file(GLOB GL_TESTS CONFIGURE_DEPENDS *_gltest.cpp)
if(GL_TESTS)
  add_executable(dimple_gltests ${GL_TESTS} gl/gl_fixture.cpp)
  target_link_libraries(dimple_gltests PRIVATE dimple_test_support dimple_app GTest::gtest_main)
  gtest_discover_tests(dimple_gltests DISCOVERY_TIMEOUT 60)
endif()

# Drives the real `dimple` binary: command line, exit codes, files written.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS *_clitest.cpp)
if(CLI_TESTS)
  add_executable(dimple_clitests ${CLI_TESTS})
  target_link_libraries(dimple_clitests PRIVATE dimple_test_support GTest::gtest_main)
  target_compile_definitions(dimple_clitests PRIVATE DIMPLE_BIN="$<TARGET_FILE:dimple>"
    DIMPLE_PROJECT_VERSION="${PROJECT_VERSION}" DIMPLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DIMPLE_CMAKE="${CMAKE_COMMAND}")
  # The README's blocks run the suite's other binaries too. Editing
  # README.md rebuilds the test of its blocks, which lists one test
  # per block, so the list ctest runs is never stale.
  set_source_files_properties(readme_clitest.cpp PROPERTIES
    COMPILE_DEFINITIONS DIMPLE_BUILD_DIR="${CMAKE_BINARY_DIR}"
    OBJECT_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
  add_dependencies(dimple_clitests dimple)
  gtest_discover_tests(dimple_clitests DISCOVERY_TIMEOUT 60)
endif()

# The committed .clang-format is applied: a source that drifts from it fails
# here, at the line that drifted, not in a later reformatting commit.
find_program(CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
file(GLOB_RECURSE FORMATTED_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
  ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h
  ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.h
  ${PROJECT_SOURCE_DIR}/fuzz/*.cpp ${PROJECT_SOURCE_DIR}/fuzz/*.h ${PROJECT_SOURCE_DIR}/shaders/*.h)
add_test(NAME Format.SourcesFollowClangFormat
  COMMAND ${CLANG_FORMAT} --dry-run --Werror ${FORMATTED_SOURCES})
