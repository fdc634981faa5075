#pragma once
// Comparing a rendered frame with the reference tracer's, the way a person
// would: snap every pixel to the scene's palette (so sRGB rounding and GPU
// float error do not count) and ignore a band around edges, where the two
// disagree about which side of a silhouette a pixel centre falls.

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace dimple::test {

// An 8-bit sRGB RGB image, rows top-to-bottom, as glReadPixels gives after a flip.
struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb; // width * height * 3

    glm::u8vec3 at(int x, int y) const;
};

// Every colour an unlit scene with a constant sky can show, as 8-bit: each
// object's colour, each checker colour, each unlit glTF material's base
// colour factor (untextured, without vertex colours), the sky's top and
// bottom. No duplicates.
std::vector<glm::u8vec3> scenePalette(const Scene& scene);

// Index of the palette entry nearest to c (squared RGB distance; ties go to
// the lower index); -1 for an empty palette.
int nearestPaletteIndex(glm::u8vec3 c, const std::vector<glm::u8vec3>& palette);

struct MatchStats {
    int pixels = 0;   // pixels compared
    int matching = 0; // of those, pixels whose snapped colours agree
    // 0 when nothing was compared, so an empty mask fails a threshold instead of passing it.
    double share() const;
};

// Compares the snapped colours of a and b over the pixels where mask != 0,
// after eroding the mask by erodePixels. Throws std::invalid_argument when
// the sizes of a, b and mask disagree.
MatchStats snappedMatch(const RgbImage& a, const RgbImage& b, const std::vector<std::uint8_t>& mask,
                        const std::vector<glm::u8vec3>& palette, int erodePixels);

// Compares a and b as snappedMatch does, but for a lit scene's gradients:
// a pixel matches when no channel differs by more than `levels`.
MatchStats closeMatch(const RgbImage& a, const RgbImage& b, const std::vector<std::uint8_t>& mask, int erodePixels,
                      int levels);

// Keeps a pixel only if every pixel within `pixels` of it (a square, so the
// band removed is at least that wide in every direction) is in the mask.
// Pixels beyond the image border do not count as outside the mask: the frame's
// edge is not a silhouette. Result is 0/1.
std::vector<std::uint8_t> erode(const std::vector<std::uint8_t>& mask, int width, int height, int pixels);

// 1 where mask == 0, 0 elsewhere.
std::vector<std::uint8_t> invert(const std::vector<std::uint8_t>& mask);

// Pixels inside the mask whose colour differs by more than `threshold` (in
// some channel) from each of its 8 neighbours: an isolated dot, which a
// person sees as a sparkle. The mirror's aliasing shows as these (issues #16
// and #21 take 48 of 255). Pixels on the image border have fewer than 8
// neighbours and are not counted. Throws std::invalid_argument when the
// sizes of image and mask disagree.
int countSpeckles(const RgbImage& image, const std::vector<std::uint8_t>& mask, int threshold);

// Bytes that differ between two frames that should be the same: every byte,
// when their sizes differ.
std::size_t differingBytes(const RgbImage& a, const RgbImage& b);

// Writes a PNG when the path ends in ".png", a binary PPM otherwise, for
// looking at a failed test. Returns false (and says why on stderr) on failure.
bool writeDebugImage(const std::string& path, const RgbImage& image);

} // namespace dimple::test

namespace glm {
// Readable GoogleTest failures for pixel colours (found by argument-dependent lookup).
template <typename T, qualifier Q> void PrintTo(const vec<3, T, Q>& v, std::ostream* os) {
    *os << '(' << +v.x << ", " << +v.y << ", " << +v.z << ')';
}
} // namespace glm
