// The shipped flat map, the file to start hand-editing from, is the built-in
// default as a file: the same size, every normal straight up, no height.
//
// It was written once by saveNormalMap(path, flatNormalMap(1024, 512)); to
// make it again, run that in a scratch program linked with dimple_core.

#include "app/session.h"
#include "scene/normal_map_file.h"
#include "scene/png_image.h"

#include <gtest/gtest.h>

namespace dimple {
namespace {

const std::string kPath = std::string(DIMPLE_ASSET_DIR) + "/flat_normal.png";

TEST(FlatNormalAsset, IsA16BitRgbaMapOfTheDefaultSize) {
    const Result<Image16> png = readPng(kPath);
    ASSERT_TRUE(png) << png.error().message;
    EXPECT_EQ(png->sourceBitDepth, 16);
    EXPECT_EQ(png->channels, 4);
    EXPECT_EQ(png->width, app::kDefaultNormalMapWidth);
    EXPECT_EQ(png->height, app::kDefaultNormalMapWidth / 2);
}

TEST(FlatNormalAsset, EqualsTheBuiltInFlatMap) {
    const Result<NormalMapImage> map = loadNormalMap(kPath, 16384);
    ASSERT_TRUE(map) << map.error().message;
    const NormalMapImage flat = flatNormalMap(app::kDefaultNormalMapWidth, app::kDefaultNormalMapWidth / 2);
    ASSERT_EQ(map->width, flat.width);
    ASSERT_EQ(map->height, flat.height);
    // 0 sits between two 16-bit levels (65535 is odd): half a step off.
    constexpr float kHalfStep = 1.0f / 65535.0f;
    for (std::size_t i = 0; i < flat.texels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            ASSERT_NEAR(map->texels[i][c], flat.texels[i][c], kHalfStep) << "texel " << i << " channel " << c;
}

} // namespace
} // namespace dimple
