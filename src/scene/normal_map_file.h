#pragma once
// A tangent-space normal map on disk: a PNG whose RGB holds the normal as
// n*0.5+0.5 and whose alpha (if any) holds height+0.5, height in ball radii.
// In memory it is laid out as the renderer uploads it.

#include "core/result.h"
#include "scene/png_image.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace dimple {

// RGBA float, rows BOTTOM-to-top (OpenGL texture order: row 0 is the image's
// bottom, the south pole). rgb is a unit normal; a is height in ball radii.
struct NormalMapImage {
    int width = 0, height = 0;
    std::vector<glm::vec4> texels{};
    std::vector<PngText> text{}; // the file's tEXt chunks, read and written as they are
    // loadNormalMap's one-line "PATH: ..." when the file does not look like a
    // normal map (a photo: texels pointing inward, lengths far from 1, not
    // 2:1); empty when it does. The map loads either way.
    std::string warning{};
};

// Refuses (with the path) anything but RGB or RGBA, anything larger than
// maxTextureSize on a side, and anything smaller than 4x2. Normals are
// normalised as read; a (near) zero vector becomes (0,0,1). RGB files have height 0.
Result<NormalMapImage> loadNormalMap(const std::string& path, int maxTextureSize);

// All (0,0,1), height 0.
NormalMapImage flatNormalMap(int width, int height);

// 16-bit RGBA PNG, saved atomically. Normals are normalised like loadNormalMap
// does, heights clamped to [-0.5, 0.5]. Quantisation is stable: saving what
// loadNormalMap read from a saved file writes the same bytes again.
Status saveNormalMap(const std::string& path, const NormalMapImage& map);
// The bytes saveNormalMap writes to `path`, for writing with other files.
Result<std::vector<std::uint8_t>> encodeNormalMap(const std::string& path, const NormalMapImage& map);

} // namespace dimple
