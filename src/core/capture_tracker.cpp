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

} // namespace

int CaptureTracker::staleFaces(const CaptureSetup& setup, std::span<const TrackedObject> objects) {
    int mask = 0;
    if (!valid_ || !sameSetup(setup, setup_)) {
        mask = kAllFaces;
        setup_ = setup;
        for (int f = 0; f < 6; ++f)
            faces_[std::size_t(f)] = frustumOf(cubeFaceProjection(setup.zNear) * cubeFaceView(setup.center, f));
        valid_ = true;
    } else {
        // Objects are matched by position in the list; a list that shifts
        // (one removed from the middle) marks the shifted ones as changed,
        // which costs a repaint, never a stale face.
        const std::size_t n = std::max(objects.size(), previous_.size());
        for (std::size_t i = 0; i < n && mask != kAllFaces; ++i) {
            const bool before = i < previous_.size(), now = i < objects.size();
            if (before && now && sameObject(previous_[i], objects[i])) continue;
            if (before) mask |= facesTouching(faces_, previous_[i].bounds);
            if (now) mask |= facesTouching(faces_, objects[i].bounds);
        }
    }
    previous_.assign(objects.begin(), objects.end());
    return mask;
}

} // namespace dimple
