#pragma once
// An 8-bit RGBA image as a sampled 2D texture, with the sampling it is
// read with: the one place textures from files are made, so a port to a GL
// without immutable storage or direct state access changes this file.

#include "gl/object.h"

#include <cstdint>
#include <string_view>

namespace dimple::gl {

struct Sampling {
    GLenum minFilter = GL_LINEAR_MIPMAP_LINEAR;
    GLenum magFilter = GL_LINEAR;
    GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT;
};

// rgba: width * height texels, row 0 first (at t = 0). srgb: the texels
// are sRGB-encoded colour, which sampling decodes to linear before
// filtering; otherwise data, read as stored. A minifying filter that uses
// mipmaps gets the full chain, generated here.
Texture imageTexture(std::string_view label, int width, int height, const std::uint8_t* rgba, bool srgb,
                     const Sampling& sampling);

} // namespace dimple::gl
