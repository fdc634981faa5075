#include "support/image_compare.h"

#include <gtest/gtest.h>

#include <vector>

namespace dimple::test {
namespace {

RgbImage grey(int width, int height, std::uint8_t level) {
    return {width, height, std::vector<std::uint8_t>(std::size_t(width * height * 3), level)};
}

void paint(RgbImage& image, int x, int y, glm::u8vec3 c) {
    const std::size_t i = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3;
    image.rgb[i] = c.x;
    image.rgb[i + 1] = c.y;
    image.rgb[i + 2] = c.z;
}

std::vector<std::uint8_t> everywhere(const RgbImage& image) {
    return std::vector<std::uint8_t>(std::size_t(image.width * image.height), 1);
}

TEST(SpeckleCount, AnIsolatedDotIsOneSpeckle) {
    RgbImage image = grey(8, 8, 100);
    paint(image, 3, 4, {100, 149, 100});
    EXPECT_EQ(countSpeckles(image, everywhere(image), 48), 1);
}

TEST(SpeckleCount, ADifferenceOfExactlyTheThresholdIsNoSpeckle) {
    RgbImage image = grey(8, 8, 100);
    paint(image, 3, 4, {100, 148, 100});
    EXPECT_EQ(countSpeckles(image, everywhere(image), 48), 0);
}

// Two touching dots of one colour are an edge's fragment, not a sparkle:
// each has a neighbour like itself.
TEST(SpeckleCount, TwoTouchingDotsAreNoSpeckles) {
    RgbImage image = grey(8, 8, 100);
    paint(image, 3, 4, {255, 0, 255});
    paint(image, 4, 5, {255, 0, 255});
    EXPECT_EQ(countSpeckles(image, everywhere(image), 48), 0);
}

TEST(SpeckleCount, OnlyPixelsInsideTheMaskAndOffTheBorderCount) {
    RgbImage image = grey(8, 8, 100);
    paint(image, 3, 4, {255, 0, 255});
    paint(image, 0, 2, {255, 0, 255});
    std::vector<std::uint8_t> mask = everywhere(image);
    EXPECT_EQ(countSpeckles(image, mask, 48), 1);
    mask[4 * 8 + 3] = 0;
    EXPECT_EQ(countSpeckles(image, mask, 48), 0);
}

TEST(SpeckleCount, AMaskOfTheWrongSizeIsRefused) {
    const RgbImage image = grey(4, 4, 0);
    EXPECT_THROW(countSpeckles(image, std::vector<std::uint8_t>(3, 1), 48), std::invalid_argument);
}

} // namespace
} // namespace dimple::test
