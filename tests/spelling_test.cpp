#include "core/spelling.h"

#include <gtest/gtest.h>

#include <array>
#include <string_view>

namespace dimple {
namespace {

TEST(Spelling, EditDistanceCountsEachKindOfSlipOnce) {
    EXPECT_EQ(editDistance("radius", "radius"), 0u);
    EXPECT_EQ(editDistance("raduis", "radius"), 1u); // two letters swapped
    EXPECT_EQ(editDistance("radus", "radius"), 1u);  // one left out
    EXPECT_EQ(editDistance("radiuss", "radius"), 1u);
    EXPECT_EQ(editDistance("rodius", "radius"), 1u);
    EXPECT_EQ(editDistance("", "sky"), 3u);
    EXPECT_EQ(editDistance("sky", ""), 3u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

constexpr std::array<std::string_view, 6> kBallKeys{"center",     "radius", "reflectance",
                                                    "normal_map", "tint",   "reflections"};

TEST(Spelling, SuggestsTheNearestKnownWord) {
    EXPECT_EQ(closestMatch("raduis", kBallKeys), "radius");
    EXPECT_EQ(closestMatch("centre", kBallKeys), "center");
    EXPECT_EQ(closestMatch("normalmap", kBallKeys), "normal_map");
    EXPECT_EQ(closestMatch("reflection", kBallKeys), "reflections");
    EXPECT_EQ(closestMatch("reflectanse", kBallKeys), "reflectance");
}

TEST(Spelling, SuggestsNothingWhenNothingIsNear) {
    EXPECT_EQ(closestMatch("speed", kBallKeys), std::nullopt);
    EXPECT_EQ(closestMatch("colour", kBallKeys), std::nullopt);
    // One letter for another is all of a one-letter word: no slip.
    const std::array<std::string_view, 1> y{"y"};
    EXPECT_EQ(closestMatch("x", y), std::nullopt);
    EXPECT_EQ(closestMatch("", kBallKeys), std::nullopt);
}

} // namespace
} // namespace dimple
