#include "core/sample_pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace dimple {
namespace {

class SamplePattern : public ::testing::TestWithParam<int> {};

// Which of the N x N grid's columns and rows an offset falls in.
glm::ivec2 cell(glm::vec2 offset, int n) { return glm::ivec2(glm::floor((offset + 0.5f) * float(n))); }

TEST_P(SamplePattern, NoTwoSamplesShareAColumnOrARow) {
    const int n = GetParam();
    const auto offsets = samplePattern(n);
    ASSERT_EQ(int(offsets.size()), n);
    std::set<int> columns, rows;
    for (const glm::vec2 o : offsets) {
        EXPECT_GT(o.x, -0.5f);
        EXPECT_LT(o.x, 0.5f);
        EXPECT_GT(o.y, -0.5f);
        EXPECT_LT(o.y, 0.5f);
        columns.insert(cell(o, n).x);
        rows.insert(cell(o, n).y);
    }
    EXPECT_EQ(int(columns.size()), n);
    EXPECT_EQ(int(rows.size()), n);
}

// Else the supersampled frame would sit shifted against the unsampled one.
TEST_P(SamplePattern, CentredOnThePixel) {
    glm::vec2 sum{0.0f};
    for (const glm::vec2 o : samplePattern(GetParam())) sum += o;
    EXPECT_NEAR(sum.x, 0.0f, 1e-5f);
    EXPECT_NEAR(sum.y, 0.0f, 1e-5f);
}

INSTANTIATE_TEST_SUITE_P(Counts, SamplePattern, ::testing::ValuesIn(kSampleCounts));

TEST(SamplePatternShape, OneSampleIsTheCentre) { EXPECT_EQ(samplePattern(1), std::vector<glm::vec2>{glm::vec2(0.0f)}); }

// The rotated grid: every sample sqrt(5)/4 of a pixel or more from the others.
TEST(SamplePatternShape, FourIsTheRotatedGrid) {
    const auto offsets = samplePattern(4);
    for (std::size_t a = 0; a < offsets.size(); ++a)
        for (std::size_t b = a + 1; b < offsets.size(); ++b)
            EXPECT_GE(glm::distance(offsets[a], offsets[b]), std::sqrt(5.0f) / 4.0f - 1e-5f);
}

TEST(SamplePatternShape, OtherCountsAreRefused) {
    EXPECT_FALSE(isSampleCount(3));
    EXPECT_FALSE(isSampleCount(0));
    EXPECT_FALSE(isSampleCount(32));
    EXPECT_THROW(samplePattern(3), std::invalid_argument);
}

} // namespace
} // namespace dimple
