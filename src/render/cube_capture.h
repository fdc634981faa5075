#pragma once
// The mirror's environment: the scene without the mirror, seen from the
// mirror's centre into the six faces of a cube map. Colour is linear RGB
// (alpha unused), and a second cube holds each texel's distance from the
// centre for the corrected reflection lookup to search against.

#include "gl/object.h"
#include "render/frame.h"

#include <array>

namespace dimple::render {

class ScenePass;

class CubeCapture {
public:
    static constexpr int kFirstViewSlot = 1; // view slots 1..6; slot 0 is the main camera

    // Mipmapped: every capture also filters the colour cube down to 1x1,
    // so the mirror can sample it by its pixels' footprint (supersampled
    // frames; the levels cost about as much again as the faces on llvmpipe).
    explicit CubeCapture(int size, bool mipmapped = false);

    int size() const { return size_; }
    bool mipmapped() const { return mipmapped_; }
    GLuint texture() const { return color_.id(); }
    // The distance alone, R16F, for the corrected lookup to search: a
    // quarter of the colour cube's bytes, which made the search's scattered
    // taps a third cheaper on llvmpipe. Written by the same draws.
    GLuint distanceTexture() const { return distance_.id(); }

    // Renders the faces whose bit is set in faceMask (bit i = GL face i),
    // each only within its rectangle of texels (CaptureTracker::staleTexels):
    // the rest of the face keeps what it holds. One pass per face: a
    // layered pass (gl_Layer) was measured slower on llvmpipe and is
    // WebGL2's to lack (README, Performance).
    void draw(glm::vec3 center, float mirrorRadius, int faceMask, const std::array<PixelRect, 6>& texels,
              ScenePass& scene, gl::UniformSlots<ViewBlock>& views, FrameStats& stats);

    static View faceView(glm::vec3 center, float mirrorRadius, int face, int size);
    // Anything nearer the centre than radius/sqrt(3) along a face axis is
    // inside the mirror, which hides it; half the radius keeps depth precise.
    static float nearPlane(float mirrorRadius) { return 0.5f * mirrorRadius; }

private:
    int size_;
    bool mipmapped_;
    gl::Texture color_;
    gl::Texture depth_;
    std::array<gl::Framebuffer, 6> faces_;
    gl::Texture distance_;
};

} // namespace dimple::render
