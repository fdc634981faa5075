#pragma once
// Copies of some rectangles of the normal map, kept on the GPU: what a
// crater is about to overwrite (read by the stamp, kept for undo), or what
// an undo is about to overwrite (kept for redo). Copies are exact, texel
// for texel, so putting a patch back restores the map bit for bit.

#include "gl/object.h"
#include "render/normal_map.h"
#include "sim/crater_footprint.h"

#include <cstddef>
#include <vector>

namespace dimple::render {

class TexelPatch {
public:
    TexelPatch() = default;
    // Copies `rects` (inside the map) out of it, side by side in one
    // texture, so a patch is one GL object however many rectangles it has.
    // Rectangles that fit no such texture are copied as their union.
    TexelPatch(const NormalMap& map, std::vector<TexelRect> rects);

    // Writes the patch back where it came from; returns what it overwrote.
    TexelPatch restore(NormalMap& map) const;

    const std::vector<TexelRect>& rects() const { return rects_; }
    // Where rectangle i's lower-left texel sits in texture().
    glm::ivec2 offset(std::size_t rect) const { return offsets_[rect]; }
    GLuint texture() const { return texture_.id(); }
    std::size_t bytes() const;

private:
    std::vector<TexelRect> rects_;
    std::vector<glm::ivec2> offsets_;
    glm::ivec2 size_{0, 0};
    gl::Texture texture_;
};

} // namespace dimple::render
