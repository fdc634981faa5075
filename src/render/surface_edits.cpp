#include "render/surface_edits.h"

#include "gl/fenced_time.h"

#include <stdexcept>

namespace dimple::render {

namespace {
TexelRect wholeMap(const NormalMap& map) { return {0, 0, map.width(), map.height()}; }
} // namespace

SurfaceEdits::SurfaceEdits(NormalMap& map, const MeshBvh& mirror, EditLimits limits)
    : map_(map), stamp_(mirror), limits_(limits), loaded_(map, {wholeMap(map)}) {}

bool SurfaceEdits::press(const Crater& crater) {
    TexelPatch before;
    const auto stamp = [&] { before = stamp_.press(map_, crater); };
    lastPressMs_.reset();
    if (fenced_)
        lastPressMs_ = gl::fencedMs(stamp);
    else
        stamp();
    if (before.rects().empty()) return false;
    record(std::move(before));
    return true;
}

void SurfaceEdits::reset() {
    record(loaded_.restore(map_));
    // The texels are the loaded ones again: so is the state.
    state_ = kLoadedState;
}

void SurfaceEdits::replace(const NormalMapImage& image) {
    if (image.width != map_.width() || image.height != map_.height())
        throw std::invalid_argument("SurfaceEdits::replace: the image is not the map's size");
    TexelPatch before(map_, {wholeMap(map_)});
    map_.upload(image);
    record(std::move(before));
}

void SurfaceEdits::record(TexelPatch before) {
    for (const Step& s : redo_) keptBytes_ -= s.patch.bytes();
    redo_.clear();
    keptBytes_ += before.bytes();
    undo_.push_back({std::move(before), state_});
    state_ = ++lastState_;
    while (!undo_.empty() && (undo_.size() > limits_.maxSteps || keptBytes_ > limits_.maxBytes)) {
        keptBytes_ -= undo_.front().patch.bytes();
        undo_.pop_front();
    }
}

// Puts the step's texels back and returns the step that undoes that; same
// rectangles, so the byte count is unchanged.
SurfaceEdits::Step SurfaceEdits::swap(const Step& step, NormalMap& map, std::uint64_t& state) {
    Step back{step.patch.restore(map), state};
    state = step.state;
    return back;
}

bool SurfaceEdits::undo() {
    if (undo_.empty()) return false;
    redo_.push_back(swap(undo_.back(), map_, state_));
    undo_.pop_back();
    return true;
}

bool SurfaceEdits::redo() {
    if (redo_.empty()) return false;
    undo_.push_back(swap(redo_.back(), map_, state_));
    redo_.pop_back();
    return true;
}

Status SurfaceEdits::save(const std::string& path) const { return saveNormalMap(path, map_.download()); }

} // namespace dimple::render
