#pragma once
// A change to a mirror's surface, as data: whatever asks for one (Space, a
// shot, `--crater`, `--shoot-at`, `bench --craters`, the panel's buttons, a
// restored autosave) says it as one of these, and render::SurfaceEdits::apply
// carries every one out the same way. Each names the mirror it is for, an
// index into Scene::mirrors.

#include "scene/normal_map_file.h"
#include "sim/crater.h"

#include <cstddef>
#include <variant>

namespace dimple {

namespace edit {
struct Press {
    std::size_t mirror;
    Crater crater;
};
struct Undo {
    std::size_t mirror;
};
struct Redo {
    std::size_t mirror;
};
// Back to the map as it was when the edits began.
struct Reset {
    std::size_t mirror;
};
// The whole map at once (a restored autosave); it must have the map's size.
struct Replace {
    std::size_t mirror;
    NormalMapImage image;
};
} // namespace edit

using EditCommand = std::variant<edit::Press, edit::Undo, edit::Redo, edit::Reset, edit::Replace>;

inline std::size_t mirrorOf(const EditCommand& command) {
    return std::visit([](const auto& c) { return c.mirror; }, command);
}

} // namespace dimple
