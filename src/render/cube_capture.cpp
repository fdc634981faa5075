#include "render/cube_capture.h"

#include "bindings.h"
#include "render/scene_pass.h"

#include <fmt/format.h>

#include <stdexcept>

namespace dimple::render {

namespace {

void checkComplete(GLuint framebuffer) {
    if (glCheckNamedFramebufferStatus(framebuffer, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("environment cube framebuffer is incomplete");
}

} // namespace

CubeCapture::CubeCapture(int size, bool mipmapped)
    : size_(size), mipmapped_(mipmapped), color_(gl::Texture::create(GL_TEXTURE_CUBE_MAP, "environment cube")),
      depth_(gl::Texture::create(GL_TEXTURE_CUBE_MAP, "environment depth")),
      distance_(gl::Texture::create(GL_TEXTURE_CUBE_MAP, "environment distance")) {
    // Otherwise one level: a frame of one sample per pixel reads level 0
    // only, and mip generation of a 512 cube costs as much as rendering it
    // on llvmpipe.
    int levels = 1;
    while (mipmapped && (size >> levels) > 0) ++levels;
    glTextureStorage2D(color_.id(), levels, GL_RGBA16F, size, size);
    glTextureStorage2D(depth_.id(), 1, GL_DEPTH_COMPONENT32F, size, size);
    glTextureParameteri(color_.id(), GL_TEXTURE_MIN_FILTER, mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(color_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(color_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(color_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    // Half floats hold SKY_DISTANCE and 1 part in 2048, finer than the
    // search's tolerances. Nearest: a filtered distance blends a near
    // silhouette with the sky behind it into surfaces that are not there.
    glTextureStorage2D(distance_.id(), 1, GL_R16F, size, size);
    glTextureParameteri(distance_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(distance_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    static constexpr GLenum kDrawBuffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    for (int face = 0; face < 6; ++face) {
        gl::Framebuffer& fb = faces_[std::size_t(face)];
        fb = gl::Framebuffer::create(fmt::format("environment face {}", face));
        glNamedFramebufferTextureLayer(fb.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0, face);
        glNamedFramebufferTextureLayer(fb.id(), GL_COLOR_ATTACHMENT1, distance_.id(), 0, face);
        glNamedFramebufferTextureLayer(fb.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0, face);
        glNamedFramebufferDrawBuffers(fb.id(), 2, kDrawBuffers);
        checkComplete(fb.id());
    }
}

View CubeCapture::faceView(glm::vec3 center, float mirrorRadius, int face, int size) {
    return makeView(center, cubeFaceView(center, face), cubeFaceProjection(nearPlane(mirrorRadius)),
                    kFirstViewSlot + face, size);
}

void CubeCapture::draw(glm::vec3 center, float mirrorRadius, int faceMask, const std::array<PixelRect, 6>& texels,
                       ScenePass& scene, gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    glViewport(0, 0, size_, size_);
    glEnable(GL_SCISSOR_TEST);
    const GLfloat clearColor[4] = {0, 0, 0, 1};
    static constexpr GLfloat kClearDistance = SKY_DISTANCE;
    static constexpr GLfloat kFarDepth = 1.0f;
    for (int face = 0; face < 6; ++face) {
        if (!(faceMask & (1 << face))) continue;
        const View view = faceView(center, mirrorRadius, face, size_);
        views.write(view.uniformSlot, viewBlock(view));
        // Clears keep to the scissor, as draws do.
        const PixelRect& r = texels[std::size_t(face)];
        glScissor(r.x, r.y, r.width, r.height);
        stats.captureTexels += r.pixels();
        ++stats.captureFaces;
        const GLuint fb = faces_[std::size_t(face)].id();
        glClearNamedFramebufferfv(fb, GL_COLOR, 0, clearColor);
        glClearNamedFramebufferfv(fb, GL_COLOR, 1, &kClearDistance);
        glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &kFarDepth);
        glBindFramebuffer(GL_FRAMEBUFFER, fb);
        scene.draw(view, views, stats);
    }
    glDisable(GL_SCISSOR_TEST);
    if (mipmapped_) glGenerateTextureMipmap(color_.id());
}

} // namespace dimple::render
