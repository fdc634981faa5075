#include "render/surface_edits.h"

#include "gl/fenced_time.h"

#include <stdexcept>
#include <utility>

namespace dimple::render {

namespace {
TexelRect wholeMap(const NormalMap& map) { return {0, 0, map.width(), map.height()}; }

template <typename... F> struct Overloaded : F... { using F::operator()...; };
template <typename... F> Overloaded(F...) -> Overloaded<F...>;
} // namespace

SurfaceEdits::Surface::Surface(NormalMap& map, const MeshBvh& bvh, History history)
    : map(&map), stamp(bvh), loaded(history == History::Kept ? TexelPatch(map, {wholeMap(map)}) : TexelPatch()) {}

SurfaceEdits::SurfaceEdits(Renderer& renderer, History history, EditLimits limits)
    : history_(history), limits_(limits) {
    surfaces_.reserve(renderer.mirrorCount());
    for (std::size_t m = 0; m < renderer.mirrorCount(); ++m)
        surfaces_.emplace_back(renderer.normalMap(m), renderer.mirrorBvh(m), history);
}

bool SurfaceEdits::apply(const EditCommand& command) {
    Surface& s = surfaces_.at(mirrorOf(command));
    return std::visit(Overloaded{[&](const edit::Press& c) { return press(s, c.crater); },
                                 [&](const edit::Undo&) { return undo(s); }, [&](const edit::Redo&) { return redo(s); },
                                 [&](const edit::Reset&) { return reset(s); },
                                 [&](const edit::Replace& c) { return replace(s, c.image); }},
                      command);
}

bool SurfaceEdits::press(Surface& s, const Crater& crater) {
    // The stamp copies what it overwrites whatever the mode: it reads the
    // copy. Without history the copy goes when this returns.
    TexelPatch before;
    const auto stamp = [&] { before = s.stamp.press(*s.map, crater); };
    lastPressMs_.reset();
    if (fenced_)
        lastPressMs_ = gl::fencedMs(stamp);
    else
        stamp();
    lastPressTexels_ = 0;
    for (const TexelRect& r : before.rects()) lastPressTexels_ += r.texels();
    if (before.rects().empty()) return false;
    record(s, std::move(before));
    return true;
}

bool SurfaceEdits::reset(Surface& s) {
    if (history_ == History::None) return false;
    record(s, s.loaded.restore(*s.map));
    // The texels are the loaded ones again: so is the state.
    s.state = kLoadedState;
    return true;
}

bool SurfaceEdits::replace(Surface& s, const NormalMapImage& image) {
    if (image.width != s.map->width() || image.height != s.map->height())
        throw std::invalid_argument("SurfaceEdits: a replacing image is not the map's size");
    TexelPatch before = history_ == History::Kept ? TexelPatch(*s.map, {wholeMap(*s.map)}) : TexelPatch();
    s.map->upload(image);
    record(s, std::move(before));
    return true;
}

void SurfaceEdits::record(Surface& s, TexelPatch before) {
    const std::uint64_t previous = std::exchange(s.state, ++s.lastState);
    if (history_ == History::None) return;
    for (const Step& step : s.redo) s.keptBytes -= step.patch.bytes();
    s.redo.clear();
    s.keptBytes += before.bytes();
    s.undo.push_back({std::move(before), previous});
    while (!s.undo.empty() && (s.undo.size() > limits_.maxSteps || s.keptBytes > limits_.maxBytes)) {
        s.keptBytes -= s.undo.front().patch.bytes();
        s.undo.pop_front();
    }
}

// Puts the step's texels back and returns the step that undoes that; same
// rectangles, so the byte count is unchanged.
SurfaceEdits::Step SurfaceEdits::swap(const Step& step, NormalMap& map, std::uint64_t& state) {
    Step back{step.patch.restore(map), state};
    state = step.state;
    return back;
}

bool SurfaceEdits::undo(Surface& s) {
    if (s.undo.empty()) return false;
    s.redo.push_back(swap(s.undo.back(), *s.map, s.state));
    s.undo.pop_back();
    return true;
}

bool SurfaceEdits::redo(Surface& s) {
    if (s.redo.empty()) return false;
    s.undo.push_back(swap(s.redo.back(), *s.map, s.state));
    s.redo.pop_back();
    return true;
}

std::size_t SurfaceEdits::historyBytes() const {
    std::size_t bytes = 0;
    for (const Surface& s : surfaces_) bytes += s.loaded.bytes() + s.keptBytes;
    return bytes;
}

Status SurfaceEdits::save(std::size_t mirror, const std::string& path) const {
    return saveNormalMap(path, map(mirror).download());
}

} // namespace dimple::render
