#include "gl/image_texture.h"

#include <bit>

namespace dimple::gl {

namespace {

bool usesMipmaps(GLenum minFilter) { return minFilter != GL_NEAREST && minFilter != GL_LINEAR; }

} // namespace

Texture imageTexture(std::string_view label, int width, int height, const std::uint8_t* rgba, bool srgb,
                     const Sampling& sampling) {
    Texture texture = Texture::create(GL_TEXTURE_2D, label);
    const GLuint id = texture.id();
    const int levels = usesMipmaps(sampling.minFilter) ? std::bit_width(unsigned(width > height ? width : height)) : 1;
    glTextureStorage2D(id, levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, width, height);
    glTextureSubImage2D(id, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    if (levels > 1) glGenerateTextureMipmap(id);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GLint(sampling.minFilter));
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GLint(sampling.magFilter));
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GLint(sampling.wrapS));
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GLint(sampling.wrapT));
    return texture;
}

} // namespace dimple::gl
