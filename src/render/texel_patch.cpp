#include "render/texel_patch.h"

#include <algorithm>

namespace dimple::render {

namespace {

// RGBA16F, the normal map's format: glCopyImageSubData needs them to match.
constexpr std::size_t kTexelBytes = 8;

TexelRect unionOf(const std::vector<TexelRect>& rects) {
    glm::ivec2 lo(INT32_MAX), hi(INT32_MIN);
    for (const TexelRect& r : rects) {
        lo = glm::min(lo, glm::ivec2(r.x, r.y));
        hi = glm::max(hi, glm::ivec2(r.x + r.width, r.y + r.height));
    }
    return {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

// Lays the rectangles out along x, else along y; returns the texture size,
// or zero when neither fits in `limit`.
glm::ivec2 pack(const std::vector<TexelRect>& rects, int limit, std::vector<glm::ivec2>& offsets) {
    for (int axis = 0; axis < 2; ++axis) {
        offsets.clear();
        glm::ivec2 size{0, 0};
        for (const TexelRect& r : rects) {
            const glm::ivec2 extent{r.width, r.height};
            offsets.push_back(axis == 0 ? glm::ivec2(size.x, 0) : glm::ivec2(0, size.y));
            size[axis] += extent[axis];
            size[1 - axis] = std::max(size[1 - axis], extent[1 - axis]);
        }
        if (size.x <= limit && size.y <= limit) return size;
    }
    return {0, 0};
}

} // namespace

TexelPatch::TexelPatch(const NormalMap& map, std::vector<TexelRect> rects) : rects_(std::move(rects)) {
    if (rects_.empty()) return;
    GLint limit = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
    size_ = pack(rects_, limit, offsets_);
    if (size_ == glm::ivec2(0)) {
        // Only near a map as large as the GL allows; the union is no larger.
        rects_ = {unionOf(rects_)};
        size_ = pack(rects_, limit, offsets_);
    }
    texture_ = gl::Texture::create(GL_TEXTURE_2D, "normal map patch");
    glTextureStorage2D(texture_.id(), 1, GL_RGBA16F, size_.x, size_.y);
    // Read with texelFetch only; nearest keeps it complete and honest.
    glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (std::size_t i = 0; i < rects_.size(); ++i) {
        const TexelRect& r = rects_[i];
        glCopyImageSubData(map.texture(), GL_TEXTURE_2D, 0, r.x, r.y, 0, texture_.id(), GL_TEXTURE_2D, 0, offsets_[i].x,
                           offsets_[i].y, 0, r.width, r.height, 1);
    }
}

TexelPatch TexelPatch::restore(NormalMap& map) const {
    TexelPatch overwritten(map, rects_);
    const GLuint target = map.writableTexture();
    for (std::size_t i = 0; i < rects_.size(); ++i) {
        const TexelRect& r = rects_[i];
        glCopyImageSubData(texture_.id(), GL_TEXTURE_2D, 0, offsets_[i].x, offsets_[i].y, 0, target, GL_TEXTURE_2D, 0,
                           r.x, r.y, 0, r.width, r.height, 1);
    }
    return overwritten;
}

std::size_t TexelPatch::bytes() const { return std::size_t(size_.x) * std::size_t(size_.y) * kTexelBytes; }

} // namespace dimple::render
