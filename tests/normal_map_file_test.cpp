// Normal map files: what the renderer gets from a PNG (row order, decoding,
// refusals), and that saving is faithful and stable.

#include "scene/normal_map_file.h"
#include "scene/png_image.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace dimple {
namespace {

using test::readFileBytes;
using test::TempDir;

constexpr int kMaxTexture = 16384;

// One 16-bit step in a normal component ([-1,1] over 65535 steps). Saving
// rounds to within half a step, but may move a component by one more step
// to find a value that survives load and save unchanged; loading normalises,
// which moves it by under half a step. So 2 steps bound the error.
constexpr float kNormalStep = 2.0f / 65535.0f;
constexpr float kNormalTolerance = 2.0f * kNormalStep;
// Heights are only rounded: half of a 1/65535 step.
constexpr float kHeightTolerance = 0.5f / 65535.0f;

NormalMapImage randomMap(int width, int height, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<float> gauss;
    std::uniform_real_distribution<float> heights(-0.5f, 0.5f);
    NormalMapImage map{.width = width, .height = height};
    for (int i = 0; i < width * height; ++i) {
        glm::vec3 n(gauss(random), gauss(random), gauss(random));
        map.texels.emplace_back(glm::normalize(n), heights(random));
    }
    return map;
}

NormalMapImage load(const std::string& path, int maxTextureSize = kMaxTexture) {
    Result<NormalMapImage> map = loadNormalMap(path, maxTextureSize);
    EXPECT_TRUE(map.ok()) << map.error().message;
    return map.ok() ? *map : NormalMapImage{};
}

std::string loadError(const std::string& path, int maxTextureSize = kMaxTexture) {
    Result<NormalMapImage> map = loadNormalMap(path, maxTextureSize);
    EXPECT_FALSE(map.ok());
    return map.ok() ? "" : map.error().message;
}

void savePng(const std::string& path, int width, int height, int channels, std::vector<std::uint16_t> pixels,
             int bitDepth = 16) {
    ASSERT_TRUE(writePngAtomic(path,
                               Image16{.width = width,
                                       .height = height,
                                       .channels = channels,
                                       .pixels = std::move(pixels),
                                       .sourceBitDepth = 16},
                               bitDepth)
                    .ok());
}

void expectNear(glm::vec4 actual, glm::vec4 expected, float tolerance) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "component " << c;
}

TEST(NormalMap, FlatMapPointsUpWithZeroHeight) {
    const NormalMapImage map = flatNormalMap(8, 4);
    EXPECT_EQ(map.width, 8);
    EXPECT_EQ(map.height, 4);
    ASSERT_EQ(map.texels.size(), 32u);
    for (const glm::vec4& t : map.texels) EXPECT_EQ(t, glm::vec4(0, 0, 1, 0));
}

TEST(NormalMap, FlatMapSavesAsTheExpectedSamples) {
    TempDir dir;
    ASSERT_TRUE(saveNormalMap(dir.file("flat.png"), flatNormalMap(4, 2)).ok());
    const Result<Image16> png = readPng(dir.file("flat.png"));
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(png->channels, 4);
    EXPECT_EQ(png->sourceBitDepth, 16);
    for (int i = 0; i < 8; ++i) {
        // 0.5 * 65535 = 32767.5 rounds up; height 0 is alpha one half.
        EXPECT_EQ(png->pixels[4 * i + 0], 32768);
        EXPECT_EQ(png->pixels[4 * i + 1], 32768);
        EXPECT_EQ(png->pixels[4 * i + 2], 65535);
        EXPECT_EQ(png->pixels[4 * i + 3], 32768);
    }
    for (const glm::vec4& t : load(dir.file("flat.png")).texels) expectNear(t, {0, 0, 1, 0}, kNormalTolerance);
}

TEST(NormalMap, RoundTripIsWithinQuantisation) {
    TempDir dir;
    const NormalMapImage map = randomMap(256, 128, 1);
    ASSERT_TRUE(saveNormalMap(dir.file("a.png"), map).ok());
    const NormalMapImage back = load(dir.file("a.png"));
    ASSERT_EQ(back.width, 256);
    ASSERT_EQ(back.height, 128);
    float worstNormal = 0.0f, worstHeight = 0.0f;
    for (std::size_t i = 0; i < map.texels.size(); ++i) {
        const glm::vec4 error = glm::abs(back.texels[i] - map.texels[i]);
        worstNormal = std::max({worstNormal, error.x, error.y, error.z});
        worstHeight = std::max(worstHeight, error.w);
        EXPECT_NEAR(glm::length(glm::vec3(back.texels[i])), 1.0f, 1e-6f);
    }
    EXPECT_LT(worstNormal, kNormalTolerance);
    EXPECT_LT(worstHeight, kHeightTolerance);
}

TEST(NormalMap, SaveLoadSaveIsByteIdentical) {
    TempDir dir;
    // Many texels, so that the vectors whose plain rounding would drift are among them.
    ASSERT_TRUE(saveNormalMap(dir.file("a.png"), randomMap(512, 256, 2)).ok());
    ASSERT_TRUE(saveNormalMap(dir.file("b.png"), load(dir.file("a.png"))).ok());
    EXPECT_EQ(readFileBytes(dir.file("a.png")), readFileBytes(dir.file("b.png")));
}

TEST(NormalMap, FileTopRowIsTheLastTexelRow) {
    TempDir dir;
    NormalMapImage map = flatNormalMap(4, 2);
    for (int x = 0; x < 4; ++x) map.texels[4 + x] = glm::vec4(1, 0, 0, 0.25f); // row 1: the top
    ASSERT_TRUE(saveNormalMap(dir.file("a.png"), map).ok());

    const Result<Image16> png = readPng(dir.file("a.png"));
    ASSERT_TRUE(png.ok());
    EXPECT_EQ(png->pixels[0], 65535); // file row 0, x = +1
    EXPECT_EQ(png->pixels[3], 49151); // (0.25 + 0.5) * 65535, rounded
    EXPECT_EQ(png->pixels[4 * 4 + 0], 32768);

    const NormalMapImage back = load(dir.file("a.png"));
    expectNear(back.texels[0], {0, 0, 1, 0}, kNormalTolerance);
    expectNear(back.texels[4], {1, 0, 0, 0.25f}, kNormalTolerance);
}

TEST(NormalMap, LoadsAHandWrittenFileBottomRowFirst) {
    TempDir dir;
    // 4x2 RGBA: file row 0 (top) all +X with alpha 1, row 1 all -Y with alpha 0.
    std::vector<std::uint16_t> pixels;
    for (int x = 0; x < 4; ++x) pixels.insert(pixels.end(), {65535, 32768, 32768, 65535});
    for (int x = 0; x < 4; ++x) pixels.insert(pixels.end(), {32768, 0, 32768, 0});
    savePng(dir.file("a.png"), 4, 2, 4, pixels);
    const NormalMapImage map = load(dir.file("a.png"));
    for (int x = 0; x < 4; ++x) {
        expectNear(map.texels[x], {0, -1, 0, -0.5f}, kNormalTolerance);
        expectNear(map.texels[4 + x], {1, 0, 0, 0.5f}, kNormalTolerance);
    }
}

TEST(NormalMap, EightBitRgbDecodesWithZeroHeight) {
    TempDir dir;
    std::vector<std::uint16_t> pixels;
    for (int i = 0; i < 8; ++i) pixels.insert(pixels.end(), {255 * 257, 128 * 257, 128 * 257});
    savePng(dir.file("a.png"), 4, 2, 3, pixels, 8);
    const float c = 2.0f * 128.0f / 255.0f - 1.0f; // 2c - 1 for c = 128/255
    const glm::vec3 expected = glm::normalize(glm::vec3(1.0f, c, c));
    for (const glm::vec4& t : load(dir.file("a.png")).texels) expectNear(t, glm::vec4(expected, 0.0f), 1e-6f);
}

TEST(NormalMap, ZeroVectorBecomesUp) {
    TempDir dir;
    // The nearest an 8-bit file gets to (0,0,0), and the 16-bit midpoint.
    std::vector<std::uint16_t> pixels;
    for (int i = 0; i < 4; ++i) pixels.insert(pixels.end(), {128 * 257, 127 * 257, 128 * 257, 65535});
    for (int i = 0; i < 4; ++i) pixels.insert(pixels.end(), {32767, 32768, 32767, 0});
    savePng(dir.file("a.png"), 4, 2, 4, pixels);
    for (const glm::vec4& t : load(dir.file("a.png")).texels) EXPECT_EQ(glm::vec3(t), glm::vec3(0, 0, 1));
}

TEST(NormalMap, SaveNormalisesAndClamps) {
    TempDir dir;
    NormalMapImage map = flatNormalMap(4, 2);
    map.texels[0] = {0, 0, 2, 3.0f};           // too long, too high
    map.texels[1] = {0, 0, 0, -3.0f};          // no direction, too low
    map.texels[2] = {NAN, 0, 1, 0};            // not a vector
    map.texels[3] = {0.0f, -0.3f, 0.4f, 0.1f}; // short
    ASSERT_TRUE(saveNormalMap(dir.file("a.png"), map).ok());
    const NormalMapImage back = load(dir.file("a.png"));
    expectNear(back.texels[0], {0, 0, 1, 0.5f}, kNormalTolerance);
    expectNear(back.texels[1], {0, 0, 1, -0.5f}, kNormalTolerance);
    expectNear(back.texels[2], {0, 0, 1, 0}, kNormalTolerance);
    expectNear(back.texels[3], {0.0f, -0.6f, 0.8f, 0.1f}, kNormalTolerance);
}

TEST(NormalMap, AnyAspectRatioLoads) {
    TempDir dir;
    for (auto [w, h] : {std::pair{4, 2}, {4, 4}, {6, 2}, {5, 3}}) {
        const std::string path = dir.file(std::to_string(w) + "x" + std::to_string(h) + ".png");
        ASSERT_TRUE(saveNormalMap(path, flatNormalMap(w, h)).ok());
        const NormalMapImage map = load(path);
        EXPECT_EQ(map.width, w);
        EXPECT_EQ(map.height, h);
    }
}

TEST(NormalMap, RefusesGreyFiles) {
    TempDir dir;
    savePng(dir.file("grey.png"), 4, 2, 1, std::vector<std::uint16_t>(8, 1000));
    EXPECT_EQ(loadError(dir.file("grey.png")),
              dir.file("grey.png") + ": has 1 channel (grey); a normal map needs RGB or RGBA");
    savePng(dir.file("ga.png"), 4, 2, 2, std::vector<std::uint16_t>(16, 1000));
    EXPECT_EQ(loadError(dir.file("ga.png")),
              dir.file("ga.png") + ": has 2 channels (grey and alpha); a normal map needs RGB or RGBA");
}

TEST(NormalMap, RefusesTooSmall) {
    TempDir dir;
    for (auto [w, h] : {std::pair{3, 2}, {4, 1}}) {
        const std::string path = dir.file("small.png");
        ASSERT_TRUE(saveNormalMap(path, flatNormalMap(w, h)).ok());
        EXPECT_EQ(loadError(path), path + ": image is " + std::to_string(w) + "x" + std::to_string(h) +
                                       " pixels; a normal map needs at least 4x2");
    }
}

TEST(NormalMap, RefusesLargerThanTheTextureLimit) {
    TempDir dir;
    ASSERT_TRUE(saveNormalMap(dir.file("a.png"), flatNormalMap(64, 32)).ok());
    EXPECT_EQ(loadError(dir.file("a.png"), 32),
              dir.file("a.png") + ": image is 64x32 pixels; the largest allowed is 32 on a side");
    EXPECT_EQ(load(dir.file("a.png"), 64).width, 64);
}

TEST(NormalMap, LoadErrorsCarryThePath) {
    TempDir dir;
    const std::string missing = dir.file("missing.png");
    EXPECT_EQ(loadError(missing), missing + ": cannot read: No such file or directory");
}

TEST(NormalMap, SaveRefusesTexelsThatDoNotFit) {
    TempDir dir;
    NormalMapImage map = flatNormalMap(4, 2);
    map.texels.pop_back();
    const Status saved = saveNormalMap(dir.file("a.png"), map);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message,
              dir.file("a.png") + ": cannot save: the normal map's texels do not fill its 4x2 size");
    EXPECT_TRUE(dir.entries().empty());
}

TEST(NormalMap, SaveIntoMissingDirectoryFails) {
    TempDir dir;
    const Status saved = saveNormalMap(dir.file("gone/a.png"), flatNormalMap(4, 2));
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message.rfind(dir.file("gone/a.png") + ": cannot save: ", 0), 0u);
}

} // namespace
} // namespace dimple
