#include "cli/gl_limits.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <unistd.h>

namespace dimple::cli {

GlLimits queryGlLimits() {
    GlLimits l;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &l.maxTextureSize);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &l.maxRenderbufferSize);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &l.maxCubeMapSize);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, l.maxViewport);
    return l;
}

Status checkFrameSize(glm::ivec2 size, const GlLimits& l) {
    const int limit = std::min({l.maxTextureSize, l.maxRenderbufferSize, l.maxViewport[0], l.maxViewport[1]});
    if (size.x > limit || size.y > limit)
        return Error{
            fmt::format("--size {}x{} is larger than this OpenGL allows ({} on a side)", size.x, size.y, limit)};
    return Ok{};
}

Status checkCubeSize(int size, const GlLimits& l) {
    if (size > l.maxCubeMapSize)
        return Error{fmt::format("--cube-size {} is larger than this OpenGL allows ({})", size, l.maxCubeMapSize)};
    return Ok{};
}

Status checkOutputPath(const std::string& path) {
    namespace fs = std::filesystem;
    if (path.empty()) return Error{"output path is empty"};
    const fs::path p(path);
    const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return Error{fmt::format("{}: directory {} does not exist", path, dir.string())};
    if (fs::exists(p, ec) && !fs::is_regular_file(p, ec))
        return Error{fmt::format("{}: exists and is not a file", path)};
    if (::access(dir.c_str(), W_OK) != 0)
        return Error{fmt::format("{}: cannot write into {}: {}", path, dir.string(), std::strerror(errno))};
    return Ok{};
}

} // namespace dimple::cli
