// A remembered window kept on the monitor: no larger than its work area, and
// moved as little as keeps it inside.

#include "app/window.h"

#include <gtest/gtest.h>

namespace dimple::app {
namespace {

// A second monitor right of a first, with a 32-pixel panel along its top.
const WorkArea kArea{{1920, 32}, {1280, 768}};

TEST(WindowPlacement, ASizeLargerThanTheWorkAreaIsCutDownToIt) {
    EXPECT_EQ(fitSize({8000, 8000}, kArea), glm::ivec2(1280, 768));
    EXPECT_EQ(fitSize({8000, 400}, kArea), glm::ivec2(1280, 400));
    EXPECT_EQ(fitSize({640, 360}, kArea), glm::ivec2(640, 360));
}

TEST(WindowPlacement, APositionOffTheAreaMovesOnlyAsFarAsItMust) {
    EXPECT_EQ(fitPosition({2000, 100}, {640, 360}, kArea), glm::ivec2(2000, 100)) << "inside: left alone";
    EXPECT_EQ(fitPosition({5000, 5000}, {640, 360}, kArea), glm::ivec2(1920 + 1280 - 640, 32 + 768 - 360));
    EXPECT_EQ(fitPosition({0, 0}, {640, 360}, kArea), glm::ivec2(1920, 32)) << "below the panel";
    EXPECT_EQ(fitPosition({2500, 500}, {4000, 4000}, kArea), glm::ivec2(1920, 32)) << "larger: the top left";
}

} // namespace
} // namespace dimple::app
