// A GIF's palette is made from the clip's frames by median cut
// (video/palette.h): colours that fit keep their exact values, and a
// gradient's 256 entries land where its pixels are.

#include "video/palette.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace dimple::video {
namespace {

std::vector<std::uint8_t> rgbaOf(const std::vector<glm::u8vec3>& colours) {
    std::vector<std::uint8_t> rgba;
    for (const glm::u8vec3 c : colours) rgba.insert(rgba.end(), {c.r, c.g, c.b, 255});
    return rgba;
}

int worstError(const Palette& palette, const std::vector<glm::u8vec3>& colours) {
    PaletteMap map(palette);
    int worst = 0;
    for (const glm::u8vec3 c : colours) {
        const glm::ivec3 d = glm::abs(glm::ivec3(palette.at(map.index(c))) - glm::ivec3(c));
        worst = std::max({worst, d.x, d.y, d.z});
    }
    return worst;
}

TEST(GifPalette, FewColoursComeBackExactly) {
    // Far apart, as a flat-shaded scene's are, and some many times over.
    const std::vector<glm::u8vec3> colours = {
        {255, 128, 0}, {200, 30, 200}, {20, 20, 20}, {255, 128, 0}, {90, 160, 255}};
    ColourHistogram histogram;
    histogram.add(rgbaOf(colours));
    const Palette palette = histogram.medianCut(256);
    EXPECT_EQ(palette.size(), 4u);
    EXPECT_EQ(worstError(palette, colours), 0);
}

TEST(GifPalette, AShadedPlaneSpendsItsEntriesWhereItsPixelsAre) {
    // 4096 colours 4 levels apart on one plane of the cube, as a lit
    // surface's shades are: 256 entries give each a patch of 4x4 colours,
    // 12 levels across, so a colour is within 6 of its patch's mean, and
    // within 10 allowing a patch to come out longer than wide. A palette
    // cut from the whole cube evenly (6x7x6 levels) would leave some over
    // 20 off.
    std::vector<glm::u8vec3> colours;
    for (int x = 0; x < 64; ++x)
        for (int y = 0; y < 64; ++y) colours.push_back({std::uint8_t(4 * x), std::uint8_t(4 * y), 128});
    ColourHistogram histogram;
    histogram.add(rgbaOf(colours));
    const Palette palette = histogram.medianCut(256);
    EXPECT_EQ(palette.size(), 256u);
    EXPECT_LE(worstError(palette, colours), 10);
}

} // namespace
} // namespace dimple::video
