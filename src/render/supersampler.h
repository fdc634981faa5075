#pragma once
// Anti-aliasing by supersampling: a frame is drawn once per sample of
// core/sample_pattern.h, the projection shifted by that sample's subpixel
// offset (FrameContext::jitterPx), and the samples are averaged in linear
// light, then encoded to sRGB once. The render command calls it for every
// frame it writes and the window for every frame it shows; one sample is
// the renderer's frame exactly, drawn straight into the target.
//
// Each sample is the renderer's finished frame, sRGB-encoded into an sRGB
// texture, which the sum reads back decoded: whatever the present pass
// does (tone mapping one day) happens per sample, before the average, and
// only the average is encoded again.

#include "gl/object.h"
#include "render/frame.h"
#include "render/offscreen_target.h"

#include <glm/glm.hpp>

#include <vector>

namespace dimple::render {

class Renderer;

class Supersampler {
public:
    explicit Supersampler(int samples = 1);
    // One of kSampleCounts (core/sample_pattern.h).
    void setSamples(int samples);
    int samples() const { return int(offsets_.size()); }

    // `frame` (whose jitterPx is ignored) as samples() samples, resolved into target.
    void render(Renderer& renderer, const FrameContext& frame, const RenderTarget& target);
    // The renderer's stats summed over the frame's samples: each one draws
    // again what the renderer draws, all but the capture, which the first
    // sample leaves current for the others.
    const FrameStats& lastStats() const { return stats_; }

private:
    void ensureTargets(glm::ivec2 size);
    void accumulate();
    void resolve(const RenderTarget& target);

    std::vector<glm::vec2> offsets_;
    gl::Program accumulate_;
    gl::Program resolve_;
    gl::VertexArray emptyVao_;
    glm::ivec2 size_{0, 0};
    gl::Texture sample_; // one sample as the renderer finished it, sRGB
    gl::Framebuffer sampleFramebuffer_;
    gl::Texture sum_; // linear rgb summed over the samples so far, a: how many
    gl::Framebuffer sumFramebuffer_;
    FrameStats stats_;
};

} // namespace dimple::render
