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
    const bool everything = !valid_ || !sameSetup(setup, setup_);
    if (everything) {
        mask = kAllFaces;
        setup_ = setup;
        for (std::size_t f = 0; f < 6; ++f) {
            faceViewProj_[f] = cubeFaceProjection(setup.zNear) * cubeFaceView(setup.center, int(f));
            faces_[f] = frustumOf(faceViewProj_[f]);
        }
        staleTexels_.fill({0, 0, setup.cubeSize, setup.cubeSize});
        valid_ = true;
    }
    current_.assign(objects.begin(), objects.end());
    // Usually in order already (the scene pass lists objects by index, then
    // projectiles by serial). Stable: objects with a repeated id keep their
    // order, so an unchanged list still pairs each with itself.
    const auto byId = [](const TrackedObject& a, const TrackedObject& b) { return a.id < b.id; };
    if (!std::is_sorted(current_.begin(), current_.end(), byId))
        std::stable_sort(current_.begin(), current_.end(), byId);
    if (!everything) {
        const int size = setup.cubeSize;
        const auto changed = [&](const TrackedObject& o) {
            mask |= touch(faces_, faceViewProj_, size, o.bounds, staleTexels_);
        };
        // Both lists by id: an id only before vanished, only now appeared;
        // one in both moved or changed its look unless it is equal.
        std::size_t before = 0, now = 0;
        while (before < previous_.size() || now < current_.size()) {
            if (now == current_.size() || (before < previous_.size() && previous_[before].id < current_[now].id)) {
                changed(previous_[before++]);
            } else if (before == previous_.size() || current_[now].id < previous_[before].id) {
                changed(current_[now++]);
            } else {
                if (!sameObject(previous_[before], current_[now])) {
                    changed(previous_[before]);
                    changed(current_[now]);
                }
                ++before;
                ++now;
            }
        }
    }
    previous_.swap(current_);
    return mask;
}

} // namespace dimple
