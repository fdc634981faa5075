#include "render/mirror_reuse.h"

namespace dimple::render {

namespace {

void copyRect(GLuint from, glm::ivec2 fromAt, GLuint to, glm::ivec2 toAt, glm::ivec2 size) {
    glCopyImageSubData(from, GL_TEXTURE_2D, 0, fromAt.x, fromAt.y, 0, to, GL_TEXTURE_2D, 0, toAt.x, toAt.y, 0, size.x,
                       size.y, 1);
}

} // namespace

bool MirrorReuse::restore(const MirrorInputs& inputs, GLuint color, GLuint depth) const {
    if (kept_ != inputs) return false;
    if (rect_.width == 0 || rect_.height == 0) return true;
    const glm::ivec2 at{rect_.x, rect_.y}, size{rect_.width, rect_.height};
    copyRect(color_.id(), {0, 0}, color, at, size);
    copyRect(depth_.id(), {0, 0}, depth, at, size);
    return true;
}

void MirrorReuse::keep(const MirrorInputs& inputs, PixelRect rect, GLuint color, GLuint depth) {
    kept_ = inputs;
    rect_ = rect;
    if (rect.width == 0 || rect.height == 0) return;
    const glm::ivec2 size{rect.width, rect.height};
    if (size.x > capacity_.x || size.y > capacity_.y) {
        // Grown, never shrunk, so a ball moving about does not reallocate every frame.
        capacity_ = glm::max(size, capacity_);
        color_ = gl::Texture::create(GL_TEXTURE_2D, "kept mirror colour");
        depth_ = gl::Texture::create(GL_TEXTURE_2D, "kept mirror depth");
        glTextureStorage2D(color_.id(), 1, kMainColorFormat, capacity_.x, capacity_.y);
        glTextureStorage2D(depth_.id(), 1, kMainDepthFormat, capacity_.x, capacity_.y);
    }
    const glm::ivec2 at{rect.x, rect.y};
    copyRect(color, at, color_.id(), {0, 0}, size);
    copyRect(depth, at, depth_.id(), {0, 0}, size);
}

} // namespace dimple::render
