// A picture sequence's name numbers its frames as printf would: the tests
// hold the pattern to what a person writing frame-%04d.png expects.

#include "cli/frame_pattern.h"

#include <gtest/gtest.h>

namespace dimple::cli {
namespace {

std::string nameOf(const std::string& pattern, int frame) {
    const auto parsed = parseFramePattern(pattern);
    EXPECT_TRUE(parsed && *parsed) << pattern;
    return parsed && *parsed ? (*parsed)->name(frame) : "";
}

TEST(FramePattern, NumbersAsPrintfDoes) {
    EXPECT_EQ(nameOf("frame-%04d.png", 7), "frame-0007.png");
    EXPECT_EQ(nameOf("frame-%04d.png", 12345), "frame-12345.png"); // a width is at least, as printf's
    EXPECT_EQ(nameOf("f%d.png", 0), "f0.png");
    EXPECT_EQ(nameOf("f%3d.png", 5), "f  5.png");
    EXPECT_EQ(nameOf("out/%02d-of-100%%.png", 3), "out/03-of-100%.png");
}

TEST(FramePattern, ANameWithoutANumberIsOneFile) {
    const auto parsed = parseFramePattern("still.png");
    ASSERT_TRUE(parsed);
    EXPECT_FALSE(parsed->has_value());
}

TEST(FramePattern, RefusesWhatPrintfWouldReadOtherwise) {
    for (const char* bad : {"f%s.png", "f%d-%d.png", "f%.png", "f%", "f%4.2d.png", "f%99d.png"}) {
        SCOPED_TRACE(bad);
        const auto parsed = parseFramePattern(bad);
        ASSERT_FALSE(parsed);
        EXPECT_NE(parsed.error().message.find(bad), std::string::npos) << parsed.error().message;
    }
}

} // namespace
} // namespace dimple::cli
