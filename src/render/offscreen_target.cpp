#include "render/offscreen_target.h"

#include <algorithm>
#include <stdexcept>

namespace dimple::render {

OffscreenTarget::OffscreenTarget(int width, int height)
    : width_(width), height_(height), color_(gl::Texture::create(GL_TEXTURE_2D, "offscreen colour")),
      framebuffer_(gl::Framebuffer::create("offscreen")) {
    glTextureStorage2D(color_.id(), 1, GL_RGBA8, width, height);
    glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
    if (glCheckNamedFramebufferStatus(framebuffer_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("offscreen framebuffer is incomplete");
}

std::vector<std::uint8_t> readPixels(const RenderTarget& target) {
    const auto rowBytes = std::size_t(target.width) * 4;
    std::vector<std::uint8_t> bottomUp(rowBytes * std::size_t(target.height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
    if (target.framebuffer == 0) glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, target.width, target.height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    std::vector<std::uint8_t> topDown(bottomUp.size());
    for (int y = 0; y < target.height; ++y)
        std::copy_n(bottomUp.begin() + std::ptrdiff_t(rowBytes * std::size_t(target.height - 1 - y)), rowBytes,
                    topDown.begin() + std::ptrdiff_t(rowBytes * std::size_t(y)));
    return topDown;
}

} // namespace dimple::render
