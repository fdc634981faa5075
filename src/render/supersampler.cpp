#include "render/supersampler.h"

#include "bindings.h"
#include "core/sample_pattern.h"
#include "gl/program.h"
#include "render/renderer.h"

#include <stdexcept>

namespace dimple::render {

namespace {

// A float sum: sixteen 8-bit samples keep every bit, and a pixel of one
// colour in all of them averages back to exactly that colour.
constexpr GLenum kSumFormat = GL_RGBA32F;

void addStats(FrameStats& sum, const FrameStats& sample) {
    sum.ms.capture += sample.ms.capture;
    sum.ms.main += sample.ms.main;
    sum.ms.mirror += sample.ms.mirror;
    sum.ms.present += sample.ms.present;
    sum.drawCalls += sample.drawCalls;
    sum.triangles += sample.triangles;
    sum.captureFaces += sample.captureFaces;
    sum.captureTexels += sample.captureTexels;
    sum.cubeSize = sample.cubeSize;
    sum.mirrorReused = sample.mirrorReused;
}

} // namespace

Supersampler::Supersampler(int samples)
    : accumulate_(gl::linkProgram("supersample accumulate program", {"fullscreen.vert", "supersample_add.frag"})),
      resolve_(gl::linkProgram("supersample resolve program", {"fullscreen.vert", "supersample_resolve.frag"})),
      emptyVao_(gl::VertexArray::create("supersample vao")) {
    setSamples(samples);
}

void Supersampler::setSamples(int samples) { offsets_ = samplePattern(samples); }

void Supersampler::ensureTargets(glm::ivec2 size) {
    if (size == size_) return;
    size_ = size;
    sample_ = gl::Texture::create(GL_TEXTURE_2D, "supersample sample");
    sum_ = gl::Texture::create(GL_TEXTURE_2D, "supersample sum");
    glTextureStorage2D(sample_.id(), 1, GL_SRGB8_ALPHA8, size.x, size.y);
    glTextureStorage2D(sum_.id(), 1, kSumFormat, size.x, size.y);
    sampleFramebuffer_ = gl::Framebuffer::create("supersample sample");
    sumFramebuffer_ = gl::Framebuffer::create("supersample sum");
    glNamedFramebufferTexture(sampleFramebuffer_.id(), GL_COLOR_ATTACHMENT0, sample_.id(), 0);
    glNamedFramebufferTexture(sumFramebuffer_.id(), GL_COLOR_ATTACHMENT0, sum_.id(), 0);
    for (GLuint fb : {sampleFramebuffer_.id(), sumFramebuffer_.id()})
        if (glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("supersample framebuffer is incomplete");
}

void Supersampler::render(Renderer& renderer, const FrameContext& frame, const RenderTarget& target) {
    if (samples() == 1) {
        FrameContext centred = frame;
        centred.jitterPx = glm::vec2(0.0f);
        renderer.render(centred, target);
        stats_ = renderer.lastStats();
        return;
    }
    ensureTargets(frame.size);
    const GLfloat zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(sumFramebuffer_.id(), GL_COLOR, 0, zero);
    stats_ = {};
    for (const glm::vec2 offset : offsets_) {
        FrameContext sample = frame;
        sample.jitterPx = offset;
        sample.footprintReflections = true;
        renderer.render(sample, {sampleFramebuffer_.id(), size_.x, size_.y});
        addStats(stats_, renderer.lastStats());
        accumulate();
    }
    resolve(target);
}

void Supersampler::accumulate() {
    glBindFramebuffer(GL_FRAMEBUFFER, sumFramebuffer_.id());
    glViewport(0, 0, size_.x, size_.y);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    glUseProgram(accumulate_.id());
    glBindTextureUnit(TEX_SOURCE, sample_.id());
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_BLEND);
}

void Supersampler::resolve(const RenderTarget& target) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    glDisable(GL_BLEND);
    // The shader encodes; a target that encodes too would do it twice.
    glDisable(GL_FRAMEBUFFER_SRGB);
    glUseProgram(resolve_.id());
    glBindTextureUnit(TEX_SOURCE, sum_.id());
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace dimple::render
