cmake_minimum_required(VERSION 3.25)
project(dimple VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DIMPLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DIMPLE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(DIMPLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/shaders.cmake)

# Each layer is one library; a layer links only the ones beneath it.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp src/scene/*.cpp src/sim/*.cpp)
add_library(dimple_core STATIC ${CORE_SOURCES})
target_include_directories(dimple_core PUBLIC src shaders)
target_compile_definitions(dimple_core PUBLIC
  DIMPLE_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
target_link_libraries(dimple_core PUBLIC glm::glm nlohmann_json::nlohmann_json fmt::fmt PNG::PNG JPEG::JPEG meshoptimizer::meshoptimizer)

file(GLOB GL_SOURCES CONFIGURE_DEPENDS src/gl/*.cpp src/render/*.cpp)
add_library(dimple_gl STATIC ${GL_SOURCES} ${DIMPLE_SHADER_CPP})
add_dependencies(dimple_gl dimple_shaders_checked)
target_link_libraries(dimple_gl PUBLIC dimple_core PkgConfig::EPOXY PkgConfig::EGL)

# Dear ImGui: Debian ships the core as libimgui and its platform backends only
# as example sources, so the GLFW and OpenGL3 ones are compiled here. The
# OpenGL3 backend gets its GL through epoxy, like the rest of dimple: its own
# bundled loader (imgl3w) indexes past an array, which UBSan rightly stops.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDEDIR} ${IMGUI_INCLUDEDIR}/backends)
target_compile_options(imgui_backends PRIVATE -w -include epoxy/gl.h) # third-party code
target_compile_definitions(imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::EPOXY glfw)

# Clips (MP4, WebM, GIF) through FFmpeg's libraries, whose types stay in src/video/.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
file(GLOB VIDEO_SOURCES CONFIGURE_DEPENDS src/video/*.cpp)
add_library(dimple_video STATIC ${VIDEO_SOURCES})
target_link_libraries(dimple_video PUBLIC dimple_core PRIVATE PkgConfig::FFMPEG)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_library(dimple_app STATIC ${APP_SOURCES})
target_link_libraries(dimple_app PUBLIC dimple_gl dimple_video glfw imgui_backends)

# The version, with `git describe` when built from a checkout, in one
# generated file: rewritten only when its text changes, so a new commit
# recompiles that file and relinks, nothing more.
find_package(Git QUIET)
set(DIMPLE_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_custom_target(dimple_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -DOUT=${DIMPLE_VERSION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${DIMPLE_VERSION_CPP} VERBATIM)
add_library(dimple_version STATIC ${DIMPLE_VERSION_CPP})
add_dependencies(dimple_version dimple_version_source)
target_include_directories(dimple_version PRIVATE src)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp)
add_library(dimple_cli STATIC ${CLI_SOURCES})
target_link_libraries(dimple_cli PUBLIC dimple_app dimple_version CLI11::CLI11)
add_executable(dimple src/cli/main.cpp)
target_link_libraries(dimple PRIVATE dimple_cli)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
if(DIMPLE_FUZZ)
  add_subdirectory(fuzz)
endif()
