#include "render/normal_map.h"

#include "core/hash.h"

#include <fmt/format.h>

#include <algorithm>

namespace dimple::render {

std::string normalMapName(const NormalMapImage& image) {
    return fmt::format("{}x{} {:016x}", image.width, image.height,
                       hashBytes(image.texels.data(), image.texels.size() * sizeof(glm::vec4)));
}

NormalMap::NormalMap(const NormalMapImage& image) { upload(image); }

void NormalMap::allocate(int width, int height) {
    width_ = width;
    height_ = height;
    texture_ = gl::Texture::create(GL_TEXTURE_2D, "normal map");
    // No mips: regenerating them after a crater would cost the whole map.
    glTextureStorage2D(texture_.id(), 1, GL_RGBA16F, width, height);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // u wraps around the mirror; v ends at the poles.
    glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(texture_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void NormalMap::upload(const NormalMapImage& image) {
    if (image.width != width_ || image.height != height_ || !texture_) allocate(image.width, image.height);
    glTextureSubImage2D(writableTexture(), 0, 0, 0, width_, height_, GL_RGBA, GL_FLOAT, image.texels.data());
    uploadedName_ = normalMapName(image);
}

NormalMapImage NormalMap::download(std::size_t maxBandBytes) const {
    NormalMapImage image;
    image.width = width_;
    image.height = height_;
    image.texels.resize(std::size_t(width_) * std::size_t(height_));
    const std::size_t rowBytes = std::size_t(width_) * sizeof(glm::vec4);
    const int band = int(std::clamp<std::size_t>(maxBandBytes / rowBytes, 1, std::size_t(height_)));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int y = 0; y < height_; y += band) {
        const int rows = std::min(band, height_ - y);
        glGetTextureSubImage(texture_.id(), 0, 0, y, 0, width_, rows, 1, GL_RGBA, GL_FLOAT,
                             static_cast<GLsizei>(rowBytes * std::size_t(rows)),
                             image.texels.data() + std::size_t(y) * std::size_t(width_));
    }
    return image;
}

} // namespace dimple::render
