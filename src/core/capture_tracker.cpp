#include "core/capture_tracker.h"

#include <algorithm>

namespace dimple {

namespace {

bool sameSetup(const CaptureSetup& a, const CaptureSetup& b) {
    return a.center == b.center && a.zNear == b.zNear && a.cubeSize == b.cubeSize && a.globalLook == b.globalLook;
}

bool sameObject(const TrackedObject& a, const TrackedObject& b) {
    return a.look == b.look && a.bounds.center == b.bounds.center && a.bounds.radius == b.bounds.radius;
}

int facesTouching(const std::array<Frustum, 6>& faces, const Sphere& s) {
    int mask = 0;
    for (int f = 0; f < 6; ++f)
        if (intersects(faces[std::size_t(f)], s)) mask |= 1 << f;
    return mask;
}

int touch(const std::array<Frustum, 6>& faces, const std::array<glm::mat4, 6>& viewProj, int size, const Sphere& s,
          std::array<PixelRect, 6>& texels) {
    const int mask = facesTouching(faces, s);
    for (int f = 0; f < 6; ++f)
        if (mask & (1 << f)) {
            const std::size_t i = std::size_t(f);
            texels[i] = unite(texels[i], pixelBounds(viewProj[i], s, {size, size}));
        }
    return mask;
}

} // namespace

int CaptureTracker::staleFaces(const CaptureSetup& setup, std::span<const TrackedObject> objects) {
    int mask = 0;
    staleTexels_.fill({});
    if (!valid_ || !sameSetup(setup, setup_)) {
        mask = kAllFaces;
        setup_ = setup;
        for (std::size_t f = 0; f < 6; ++f) {
            faceViewProj_[f] = cubeFaceProjection(setup.zNear) * cubeFaceView(setup.center, int(f));
            faces_[f] = frustumOf(faceViewProj_[f]);
        }
        staleTexels_.fill({0, 0, setup.cubeSize, setup.cubeSize});
        valid_ = true;
    } else {
        // Objects are matched by position in the list; a list that shifts
        // (one removed from the middle) marks the shifted ones as changed,
        // which costs a repaint, never a stale face.
        const std::size_t n = std::max(objects.size(), previous_.size());
        const int size = setup.cubeSize;
        for (std::size_t i = 0; i < n; ++i) {
            const bool before = i < previous_.size(), now = i < objects.size();
            if (before && now && sameObject(previous_[i], objects[i])) continue;
            if (before) mask |= touch(faces_, faceViewProj_, size, previous_[i].bounds, staleTexels_);
            if (now) mask |= touch(faces_, faceViewProj_, size, objects[i].bounds, staleTexels_);
        }
    }
    previous_.assign(objects.begin(), objects.end());
    return mask;
}

} // namespace dimple
