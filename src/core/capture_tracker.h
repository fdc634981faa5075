#pragma once
// Decides which faces of the mirror's environment cube must be rendered
// again, and which texels of them. A face is stale when something visible
// in it changed since the previous frame: an object that moved, appeared,
// vanished or changed its look, wherever it was before or is now; only the
// texels those places cover need drawing again. Everything else in the cube
// is still exactly what a fresh capture would draw, so reflections are never
// stale and a static scene costs no capture at all.

#include "core/view_math.h"

#include <cstdint>
#include <span>
#include <vector>

namespace dimple {

struct TrackedObject {
    Sphere bounds;
    std::uint64_t look; // anything that changes its pixels besides its place (size, colour, ...)
};

struct CaptureSetup {
    glm::vec3 center;
    float zNear;
    int cubeSize;
    std::uint64_t globalLook; // sky, light: a change repaints every face
};

class CaptureTracker {
public:
    static constexpr int kAllFaces = 0x3f;

    // Faces to render this frame (bit i = GL face i). Assumes the caller
    // renders exactly those, so the next call compares against this frame.
    int staleFaces(const CaptureSetup& setup, std::span<const TrackedObject> objects);
    // After staleFaces: for each face it returned, the texels (of the
    // setup's cubeSize square) to clear and draw again; for a face it did
    // not, empty. A changed object's bounds, where it was and where it is,
    // and the whole face when everything changed.
    const std::array<PixelRect, 6>& staleTexels() const { return staleTexels_; }

    // After anything the tracker cannot see (a new renderer, a lost context).
    void invalidate() { valid_ = false; }

private:
    bool valid_ = false;
    CaptureSetup setup_{};
    std::vector<TrackedObject> previous_;
    std::array<Frustum, 6> faces_{};
    std::array<glm::mat4, 6> faceViewProj_{};
    std::array<PixelRect, 6> staleTexels_{};
};

} // namespace dimple
