// A file that is not a normal map (a photo, most often) still loads, with one
// warning that says what gives it away; the maps people make on purpose,
// painted, dented or flat, load without one.

#include "scene/normal_map_file.h"
#include "scene/png_image.h"
#include "support/painted_images.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>

namespace dimple {
namespace {

using test::TempDir;

std::string warningOf(const std::string& path) {
    const Result<NormalMapImage> map = loadNormalMap(path, 16384);
    EXPECT_TRUE(map) << "it still loads: " << map.error().message;
    return map ? map->warning : "";
}

std::string warningOf(const TempDir& dir, const Image16& image) {
    const std::string path = dir.file("map.png");
    EXPECT_TRUE(writePngAtomic(path, image, 8));
    return warningOf(path);
}

// Every texel the same stored vector, 8-bit RGB.
Image16 uniformMap(int width, int height, glm::vec3 stored) {
    Image16 image{.width = width, .height = height, .channels = 3};
    const glm::vec3 colour = glm::round((stored * 0.5f + 0.5f) * 255.0f) * 257.0f;
    for (int i = 0; i < width * height; ++i)
        for (int c = 0; c < 3; ++c) image.pixels.push_back(std::uint16_t(colour[c]));
    return image;
}

bool mentions(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(NormalMapWarning, TheShippedFlatMapHasNone) {
    EXPECT_EQ(warningOf(std::string(DIMPLE_ASSET_DIR) + "/flat_normal.png"), "");
}

TEST(NormalMapWarning, AHandPaintedMapHasNone) {
    const TempDir dir;
    EXPECT_EQ(warningOf(dir, test::paintedNormalMap(512, 256)), "");
}

TEST(NormalMapWarning, ASavedMapHasNone) {
    // Tilted every way, as a dented map's crater walls are (the real dented
    // map, pressed by the renderer, is the command-line test's).
    const TempDir dir;
    NormalMapImage map = flatNormalMap(64, 32);
    for (std::size_t i = 0; i < map.texels.size(); ++i) {
        const float tilt = 1.2f * float(i % 7) / 6.0f, azimuth = float(i);
        map.texels[i] =
            glm::vec4(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt), -0.01f);
    }
    ASSERT_TRUE(saveNormalMap(dir.file("saved.png"), map));
    EXPECT_EQ(warningOf(dir.file("saved.png")), "");
}

TEST(NormalMapWarning, APhotoHasOneThatNamesTheFileAndStillLoads) {
    const TempDir dir;
    const std::string warning = warningOf(dir, test::photoLikeImage(640, 480));
    EXPECT_TRUE(warning.starts_with(dir.file("map.png") + ": ")) << warning;
    EXPECT_TRUE(mentions(warning, "point inward")) << warning;
    EXPECT_TRUE(mentions(warning, "640x480")) << warning;
    EXPECT_EQ(warning.find('\n'), std::string::npos) << "one line";
}

TEST(NormalMapWarning, APhotoCroppedToTwoByOneIsStillNamedByItsTexels) {
    const TempDir dir;
    const std::string warning = warningOf(dir, test::photoLikeImage(640, 320));
    EXPECT_TRUE(mentions(warning, "not a normal map")) << warning;
    EXPECT_FALSE(mentions(warning, "2:1")) << warning;
}

struct OddCase {
    const char* name;
    Image16 image;
    const char* says;       // the warning names this problem
    const char* saysNot[2]; // and not these
};

void PrintTo(const OddCase& c, std::ostream* os) { *os << c.name; }

class OddMap : public ::testing::TestWithParam<OddCase> {};

TEST_P(OddMap, IsNamedForWhatIsWrongAndNothingElse) {
    const OddCase& c = GetParam();
    const TempDir dir;
    const std::string warning = warningOf(dir, c.image);
    EXPECT_TRUE(mentions(warning, c.says)) << warning;
    for (const char* other : c.saysNot) EXPECT_FALSE(mentions(warning, other)) << warning;
}

// 20 degrees off the vertical: a unit normal, tilted as a dent's wall.
const glm::vec3 kTilted(0.342f, 0.0f, 0.94f);

INSTANTIATE_TEST_SUITE_P(
    NormalMapWarning, OddMap,
    ::testing::Values(
        OddCase{"Inward", uniformMap(64, 32, kTilted* glm::vec3(1, 1, -1)), "point inward", {"lengths", "2:1"}},
        // Mid grey, the colour that shows as a flat grey disc: every length about 0.
        OddCase{"Short", uniformMap(64, 32, {0.0f, 0.0f, 0.1f}), "lengths far from 1", {"inward", "2:1"}},
        OddCase{"Long", uniformMap(64, 32, {0.9f, 0.9f, 0.9f}), "lengths far from 1", {"inward", "2:1"}},
        OddCase{"Square", uniformMap(64, 64, kTilted), "wants a 2:1 map", {"inward", "not a normal map"}}),
    [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace dimple
