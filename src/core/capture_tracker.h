#pragma once
// Decides which faces of the mirror's environment cube must be rendered
// again, and which texels of them. A face is stale when something visible
// in it changed since the previous frame: an object that moved, appeared,
// vanished or changed its look, wherever it was before or is now; only the
// texels those places cover need drawing again. Everything else in the cube
// is still exactly what a fresh capture would draw, so reflections are never
// stale and a static scene costs no capture at all.
//
// Objects are matched from frame to frame by id, not by their place in the
// list, so drawing them in another order (sorted by material) re-captures
// nothing. An id only saves work: a wrong or repeated one costs repaints,
// never a stale face.

#include "core/view_math.h"

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dimple {

struct TrackedObject {
    std::uint64_t id; // the same thing from frame to frame: trackedId, transientTrackedId
    Sphere bounds;
    std::uint64_t look; // anything that changes its pixels besides its place (size, colour, ...)
};

// The id of part `part` of Scene::objects[objectIndex]: 0 for a built-in
// shape, a model's asset instance index for a model's nodes. An object's
// index stays put while the scene is drawn, whatever the draw order; an
// object removed from the middle renumbers those after it, which repaints
// them once.
constexpr std::uint64_t trackedId(std::size_t objectIndex, std::uint32_t part) {
    assert(objectIndex < (std::uint64_t(1) << 31));
    return std::uint64_t(objectIndex) << 32 | part;
}

// The id of a transient object (a projectile) from its own serial number:
// the top bit, which no scene object's id has, keeps the two apart.
constexpr std::uint64_t transientTrackedId(std::uint64_t serial) {
    constexpr std::uint64_t kTransient = std::uint64_t(1) << 63;
    assert(serial < kTransient);
    return kTransient | serial;
}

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
    std::vector<TrackedObject> previous_; // by id
    std::vector<TrackedObject> current_;  // this frame's, sorted by id
    std::array<Frustum, 6> faces_{};
    std::array<glm::mat4, 6> faceViewProj_{};
    std::array<PixelRect, 6> staleTexels_{};
};

} // namespace dimple
