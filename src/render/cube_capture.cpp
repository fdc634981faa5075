#include "render/cube_capture.h"

#include "bindings.h"
#include "render/scene_pass.h"

#include <fmt/format.h>

#include <stdexcept>

namespace dimple::render {

namespace {

// Twin of the CubeFaces block in shaders/object_layered.vert.
struct CubeFacesBlock {
    glm::mat4 viewProj[6];
    glm::ivec4 faces[2];
    glm::ivec4 count;
};
static_assert(sizeof(CubeFacesBlock) == 6 * 64 + 3 * 16);

void checkComplete(GLuint framebuffer) {
    if (glCheckNamedFramebufferStatus(framebuffer, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("environment cube framebuffer is incomplete");
}

} // namespace

CubeCapture::CubeCapture(int size)
    : size_(size), color_(gl::Texture::create(GL_TEXTURE_CUBE_MAP, "environment cube")),
      depth_(gl::Texture::create(GL_TEXTURE_CUBE_MAP, "environment depth")),
      distance_(gl::Texture::create(GL_TEXTURE_CUBE_MAP, "environment distance")),
      layered_(gl::Framebuffer::create("environment, all faces")), faceBlock_(gl::Buffer::create("environment faces")) {
    // One level: a perfect mirror samples level 0 only, and mip generation
    // of a 512 cube costs as much as rendering it on llvmpipe.
    glTextureStorage2D(color_.id(), 1, GL_RGBA16F, size, size);
    glTextureStorage2D(depth_.id(), 1, GL_DEPTH_COMPONENT32F, size, size);
    glTextureParameteri(color_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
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
    glNamedFramebufferTexture(layered_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
    glNamedFramebufferTexture(layered_.id(), GL_COLOR_ATTACHMENT1, distance_.id(), 0);
    glNamedFramebufferTexture(layered_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
    glNamedFramebufferDrawBuffers(layered_.id(), 2, kDrawBuffers);
    checkComplete(layered_.id());
    glNamedBufferStorage(faceBlock_.id(), sizeof(CubeFacesBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

View CubeCapture::faceView(glm::vec3 center, float mirrorRadius, int face, int size) {
    return makeView(center, cubeFaceView(center, face), cubeFaceProjection(nearPlane(mirrorRadius)),
                    kFirstViewSlot + face, size);
}

void CubeCapture::draw(glm::vec3 center, float mirrorRadius, int faceMask, const std::array<PixelRect, 6>& texels,
                       CaptureMethod method, ScenePass& scene, gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    glViewport(0, 0, size_, size_);
    glEnable(GL_SCISSOR_TEST);
    // A layered draw has one scissor for every face: the rectangles' union.
    PixelRect all;
    if (method == CaptureMethod::Layered)
        for (int face = 0; face < 6; ++face)
            if (faceMask & (1 << face)) all = unite(all, texels[std::size_t(face)]);
    const auto drawnTexels = [&](int face) -> const PixelRect& {
        return method == CaptureMethod::Layered ? all : texels[std::size_t(face)];
    };
    const GLfloat clearColor[4] = {0, 0, 0, 1};
    static constexpr GLfloat kClearDistance = SKY_DISTANCE;
    static constexpr GLfloat kFarDepth = 1.0f;
    std::array<View, 6> drawn;
    std::array<int, 6> drawnFace{};
    std::size_t count = 0;
    for (int face = 0; face < 6; ++face) {
        if (!(faceMask & (1 << face))) continue;
        const View view = faceView(center, mirrorRadius, face, size_);
        views.write(view.uniformSlot, viewBlock(view));
        drawnFace[count] = face;
        drawn[count++] = view;
        // Faces are cleared one by one either way: a layered clear would
        // also wipe the faces that are not drawn again. Clears keep to the
        // scissor, as draws do.
        const PixelRect& r = drawnTexels(face);
        glScissor(r.x, r.y, r.width, r.height);
        stats.captureTexels += r.pixels();
        const GLuint fb = faces_[std::size_t(face)].id();
        glClearNamedFramebufferfv(fb, GL_COLOR, 0, clearColor);
        glClearNamedFramebufferfv(fb, GL_COLOR, 1, &kClearDistance);
        glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &kFarDepth);
    }
    if (count == 0) {
        glDisable(GL_SCISSOR_TEST);
        return;
    }
    stats.captureFaces += int(count);
    const std::span<const View> faces(drawn.data(), count);
    if (method == CaptureMethod::Layered) {
        // The shader reads only the drawn faces' matrices.
        CubeFacesBlock block{};
        for (std::size_t i = 0; i < count; ++i) {
            block.viewProj[drawnFace[i]] = drawn[i].viewProj;
            block.faces[i / 4][int(i % 4)] = drawnFace[i];
        }
        block.count.x = int(count);
        glNamedBufferSubData(faceBlock_.id(), 0, sizeof(block), &block);
        glBindBufferBase(GL_UNIFORM_BUFFER, UBO_CUBE_FACES, faceBlock_.id());
        // The clears left the scissor at the union, which the draws share.
        glBindFramebuffer(GL_FRAMEBUFFER, layered_.id());
        scene.drawLayered(faces, views, stats);
    }
    for (std::size_t i = 0; i < count; ++i) {
        glBindFramebuffer(GL_FRAMEBUFFER, faces_[std::size_t(drawnFace[i])].id());
        if (method == CaptureMethod::Layered) {
            scene.drawModelsAndSky(drawn[i], views, stats);
        } else {
            const PixelRect& r = texels[std::size_t(drawnFace[i])];
            glScissor(r.x, r.y, r.width, r.height);
            scene.draw(drawn[i], views, stats);
        }
    }
    glDisable(GL_SCISSOR_TEST);
}

} // namespace dimple::render
