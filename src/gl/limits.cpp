#include "gl/limits.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>

namespace dimple::gl {

Limits queryLimits() {
    Limits l;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &l.maxTextureSize);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &l.maxRenderbufferSize);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &l.maxCubeMapSize);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, l.maxViewport);
    return l;
}

Status checkFrameSize(glm::ivec2 size, const Limits& l) {
    const int limit = std::min({l.maxTextureSize, l.maxRenderbufferSize, l.maxViewport[0], l.maxViewport[1]});
    if (size.x > limit || size.y > limit)
        return Error{
            fmt::format("--size {}x{} is larger than this OpenGL allows ({} on a side)", size.x, size.y, limit)};
    return Ok{};
}

Status checkCubeSize(int size, const Limits& l) {
    if (size == 0) return Ok{};
    if (size > l.maxCubeMapSize)
        return Error{fmt::format("--cube-size {} is larger than this OpenGL allows ({})", size, l.maxCubeMapSize)};
    // The largest size is per side; memory can run out first (llvmpipe makes
    // no texture over 1 GiB: a 8192 cube of RGBA16F is 3 GiB). A proxy asks
    // the driver without allocating; it answers 0 wide for a cube it cannot
    // make. Drivers that check only the sides (NVIDIA's) say yes to anything
    // within them, and a card short of memory still fails when it allocates.
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA16F, size, size, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
    GLint width = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &width);
    if (width == 0)
        return Error{
            fmt::format("--cube-size {}: this OpenGL cannot make a cube map that large ({:.1f} GiB of RGBA16F)", size,
                        6.0 * 8.0 * double(size) * size / double(1 << 30))};
    return Ok{};
}

} // namespace dimple::gl
