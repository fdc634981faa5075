#pragma once
// The shaders of shaders/, expanded and compiled into the binary by
// cmake/embed_shaders.cmake.

#include <string_view>
#include <vector>

namespace dimple::gl {

struct ShaderSource {
    std::string_view name; // file name in shaders/, e.g. "mirror.frag"
    std::string_view text; // with includes expanded
};

const std::vector<ShaderSource>& embeddedShaders();

// Index N in a `#line L N` directive, or in a driver log's "N:L", names this file.
const std::vector<std::string_view>& shaderFileNames();

} // namespace dimple::gl
