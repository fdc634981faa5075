// JPEG pictures: what encodeJpeg writes is a JPEG that libjpeg reads back as
// the picture, near enough to pass for it, and --quality trades size for loss.

#include "scene/jpeg_image.h"
#include "support/painted_images.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace dimple {
namespace {

std::vector<std::uint8_t> encoded(const Image16& image, int quality) {
    Result<std::vector<std::uint8_t>> bytes = encodeJpeg("picture.jpg", image, quality);
    EXPECT_TRUE(bytes) << bytes.error().message;
    return bytes ? *bytes : std::vector<std::uint8_t>{};
}

// Mean absolute difference in 8-bit levels over every sample.
double meanLevelError(const Image16& a, const Image16& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(int(a.pixels[i] / 257) - int(b.pixels[i] / 257));
    return sum / double(a.pixels.size());
}

TEST(JpegImage, WritesAJpegThatReadsBackAsThePicture) {
    // Odd sizes: rows and 8x8 blocks that do not divide evenly.
    const Image16 picture = test::photoLikeImage(161, 97);
    const std::vector<std::uint8_t> bytes = encoded(picture, 90);
    ASSERT_GE(bytes.size(), 4u);
    // The start-of-image and end-of-image markers.
    EXPECT_EQ(bytes[0], 0xFF);
    EXPECT_EQ(bytes[1], 0xD8);
    EXPECT_EQ(bytes[bytes.size() - 2], 0xFF);
    EXPECT_EQ(bytes[bytes.size() - 1], 0xD9);
    const Result<Image16> back = decodeJpeg(bytes, "picture.jpg");
    ASSERT_TRUE(back) << back.error().message;
    ASSERT_EQ(back->width, 161);
    ASSERT_EQ(back->height, 97);
    ASSERT_EQ(back->channels, 3);
    // At quality 90 the loss is a level or two on average; this picture's
    // grain is the worst case for JPEG, and 3 levels still cannot be seen.
    EXPECT_LT(meanLevelError(picture, *back), 3.0);
}

TEST(JpegImage, HigherQualityIsALargerFileAndACloserPicture) {
    const Image16 picture = test::photoLikeImage(320, 200);
    std::size_t lastSize = 0;
    double lastError = 1e9;
    for (int quality : {1, 25, 50, 75, 90, 100}) {
        SCOPED_TRACE(quality);
        const std::vector<std::uint8_t> bytes = encoded(picture, quality);
        EXPECT_GT(bytes.size(), lastSize);
        const Result<Image16> back = decodeJpeg(bytes, "picture.jpg");
        ASSERT_TRUE(back) << back.error().message;
        const double error = meanLevelError(picture, *back);
        EXPECT_LT(error, lastError);
        lastSize = bytes.size();
        lastError = error;
    }
}

TEST(JpegImage, ACutOffFileIsAnErrorNamingIt) {
    std::vector<std::uint8_t> bytes = encoded(test::photoLikeImage(64, 64), 90);
    bytes.resize(bytes.size() / 2);
    const Result<Image16> back = decodeJpeg(bytes, "half.jpg");
    ASSERT_FALSE(back);
    EXPECT_TRUE(back.error().message.starts_with("half.jpg: ")) << back.error().message;
    EXPECT_FALSE(decodeJpeg(std::vector<std::uint8_t>{'n', 'o', 'p', 'e'}, "nope.jpg"));
}

} // namespace
} // namespace dimple
