#include "render/surface_edits.h"

namespace dimple::render {

namespace {
TexelRect wholeMap(const NormalMap& map) {
    return {0, 0, map.width(), map.height()};
}
} // namespace

SurfaceEdits::SurfaceEdits(NormalMap& map, const Mesh& mesh, EditLimits limits)
    : map_(map), stamp_(mesh), limits_(limits), loaded_(map, {wholeMap(map)}) {}

bool SurfaceEdits::press(const Crater& crater) {
    TexelPatch before = stamp_.press(map_, crater);
    if (before.rects().empty()) return false;
    record(std::move(before));
    return true;
}

void SurfaceEdits::reset() {
    record(loaded_.restore(map_));
}

void SurfaceEdits::record(TexelPatch before) {
    for (const TexelPatch& p : redo_)
        keptBytes_ -= p.bytes();
    redo_.clear();
    keptBytes_ += before.bytes();
    undo_.push_back(std::move(before));
    while (!undo_.empty() && (undo_.size() > limits_.maxSteps || keptBytes_ > limits_.maxBytes)) {
        keptBytes_ -= undo_.front().bytes();
        undo_.pop_front();
    }
}

bool SurfaceEdits::undo() {
    if (undo_.empty()) return false;
    // Same rectangles, so the byte count is unchanged.
    redo_.push_back(undo_.back().restore(map_));
    undo_.pop_back();
    return true;
}

bool SurfaceEdits::redo() {
    if (redo_.empty()) return false;
    undo_.push_back(redo_.back().restore(map_));
    redo_.pop_back();
    return true;
}

Status SurfaceEdits::save(const std::string& path) const {
    return saveNormalMap(path, map_.download());
}

} // namespace dimple::render
