// When the bench may time passes with GL_TIME_ELAPSED queries instead of
// glFinish fences: only when every pass agrees with its fenced time.

#include "core/pass_timer.h"

#include <gtest/gtest.h>

#include <array>

namespace dimple {
namespace {

using Passes = std::array<double, 4>; // capture, main, mirror, present

TEST(PassTimer, QueriesThatAgreeWithTheFencesAreBelieved) {
    // A GPU: each pass a little under its fenced time (the fence adds the wait).
    EXPECT_TRUE(timerQueriesBelievable(Passes{0.0, 0.8, 0.4, 0.1}, Passes{0.0, 1.0, 0.5, 0.15}));
}

TEST(PassTimer, QueriesThatSeeAlmostNothingAreNot) {
    // llvmpipe fenced: 0.02 ms for a 6 ms pass.
    EXPECT_FALSE(timerQueriesBelievable(Passes{0.0, 0.02, 0.01, 0.01}, Passes{0.0, 6.0, 3.0, 4.0}));
}

TEST(PassTimer, QueriesThatMoveTimeBetweenPassesAreNot) {
    // llvmpipe unfenced: the main pass's work lands in the mirror's query.
    // The total is about right; the passes are not.
    EXPECT_FALSE(timerQueriesBelievable(Passes{0.0, 1.9, 48.7, 19.2}, Passes{0.0, 33.7, 24.8, 22.3}));
}

TEST(PassTimer, PassesThatDidNotRunAreNotCompared) {
    EXPECT_TRUE(timerQueriesBelievable(Passes{5.0, 1.0, 1.0, 1.0}, Passes{0.0, 1.0, 1.0, 1.0}))
        << "no capture when nothing moved: nothing to compare it with";
    EXPECT_FALSE(timerQueriesBelievable(Passes{0.0, 0.0, 0.0, 0.0}, Passes{0.0, 0.0, 0.0, 0.0}))
        << "no pass ran at all: nothing shows the queries work";
}

} // namespace
} // namespace dimple
