#pragma once
// Decides which faces of the mirror's environment cube must be rendered
// again. A face is stale when something visible in it changed since the
// previous frame: an object that moved, appeared, vanished or changed its
// look, wherever it was before or is now. Everything else in the cube is
// still exactly what a fresh capture would draw, so reflections are never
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

    // After anything the tracker cannot see (a new renderer, a lost context).
    void invalidate() { valid_ = false; }

private:
    bool valid_ = false;
    CaptureSetup setup_{};
    std::vector<TrackedObject> previous_;
    std::array<Frustum, 6> faces_{};
};

} // namespace dimple
