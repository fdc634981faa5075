#pragma once
// The mirror's pixels in a frame: the normals view draws the mirror alone on
// black, and no unit normal encodes as black.

#include "gl/gl_fixture.h"

#include <cstdint>
#include <vector>

namespace dimple::test {

inline std::vector<std::uint8_t> mirrorMask(render::Renderer& renderer, const Scene& scene, FrameRequest request) {
    request.view = render::MirrorView::Normals;
    const RgbImage normals = renderFrame(renderer, scene, request);
    std::vector<std::uint8_t> mask(std::size_t(request.size.x) * std::size_t(request.size.y));
    for (std::size_t i = 0; i < mask.size(); ++i)
        mask[i] = normals.rgb[3 * i] != 0 || normals.rgb[3 * i + 1] != 0 || normals.rgb[3 * i + 2] != 0;
    return mask;
}

} // namespace dimple::test
