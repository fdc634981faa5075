// The crater's shape as a person would describe it: a bowl as deep as asked,
// a raised rim, no step or kink where it meets the untouched surface, and
// about as much metal in the rim as the bowl pushed out.

#include "sim/crater_profile.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace dimple {
namespace {

constexpr float kRadius = 0.3f;
constexpr float kDepth = 0.05f;

double height(double d) { return craterHeight(float(d), kRadius, kDepth); }

TEST(CraterProfile, IsAsDeepAsAskedAtTheCentreAndFlatBeyondTheRadius) {
    EXPECT_FLOAT_EQ(craterHeight(0.0f, kRadius, kDepth), -kDepth);
    EXPECT_EQ(craterHeight(kRadius, kRadius, kDepth), 0.0f);
    EXPECT_EQ(craterHeight(2.0f * kRadius, kRadius, kDepth), 0.0f);
    EXPECT_EQ(craterSlope(kRadius, kRadius, kDepth), 0.0f);
    EXPECT_EQ(craterSlope(0.0f, kRadius, kDepth), 0.0f);
}

TEST(CraterProfile, HasARaisedRimInsideItsRadius) {
    double best = -1.0, at = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        const double d = kRadius * i / 1000.0;
        if (height(d) > best) best = height(d), at = d;
    }
    // h(s) = depth (1 - s)^3 (5 s - 1) peaks at s = 0.4: 0.216 depth at 0.632 r.
    EXPECT_NEAR(best, 0.216 * kDepth, 1e-4 * kDepth);
    EXPECT_NEAR(at / kRadius, std::sqrt(0.4), 2e-3);
}

TEST(CraterProfile, RimHoldsWhatTheBowlPushedOut) {
    // The integral of h over the disc, by the midpoint rule.
    double volume = 0.0, bowl = 0.0;
    constexpr int kSteps = 20000;
    for (int i = 0; i < kSteps; ++i) {
        const double d = kRadius * (i + 0.5) / kSteps;
        const double ring = height(d) * glm::two_pi<double>() * d * (kRadius / kSteps);
        volume += ring;
        bowl += std::min(ring, 0.0);
    }
    // Exact zero, less float rounding in h and the quadrature's error.
    EXPECT_LT(std::abs(volume), 1e-4 * std::abs(bowl));
}

TEST(CraterProfile, SlopeIsTheDerivativeOfHeight) {
    for (int i = 1; i < 100; ++i) {
        const double d = kRadius * i / 100.0, h = 1e-4 * kRadius;
        const double numeric = (height(d + h) - height(d - h)) / (2 * h);
        // Float heights over a 2e-4 r step: about 1e-3 depth/r of rounding.
        EXPECT_NEAR(craterSlope(float(d), kRadius, kDepth), numeric, 2e-3 * kDepth / kRadius) << "d = " << d;
    }
}

TEST(CraterProfile, BowlClimbsOutwardsAndTheRimFallsAway) {
    for (int i = 1; i < 100; ++i) {
        const float d = kRadius * float(i) / 100.0f;
        const float slope = craterSlope(d, kRadius, kDepth);
        if (d < 0.63f * kRadius) {
            EXPECT_GT(slope, 0.0f) << d;
        } else if (d > 0.64f * kRadius) {
            EXPECT_LT(slope, 0.0f) << d;
        }
    }
}

TEST(CraterProfile, MeetsTheSurfaceWithoutAKink) {
    // Slope and curvature both fade to nothing at the edge: a mirror shows a
    // step in either as a line in the reflection. Near the edge the slope
    // goes as (r - d)^2 and the curvature as (r - d), so a thousandth of the
    // radius in, both are tiny beside their largest values.
    float steepest = 0.0f;
    for (int i = 0; i <= 1000; ++i)
        steepest = std::max(steepest, std::abs(craterSlope(kRadius * float(i) / 1000.0f, kRadius, kDepth)));
    const float centreCurvature = 16.0f * kDepth / (kRadius * kRadius); // h'' at d = 0
    const float nearEdge = 0.999f * kRadius, dd = 1e-4f * kRadius;
    const float curvature =
        (craterSlope(nearEdge + dd, kRadius, kDepth) - craterSlope(nearEdge - dd, kRadius, kDepth)) / (2 * dd);
    EXPECT_LT(std::abs(craterSlope(nearEdge, kRadius, kDepth)), 1e-4f * steepest);
    EXPECT_LT(std::abs(curvature), 0.02f * centreCurvature);
}

TEST(CraterOffset, UndoesTheElongation) {
    Crater c{{0, 0, 1}, {0, 0, 1}, 0.2f, 0.05f, {1, 0, 0}, 2.0f};
    EXPECT_FLOAT_EQ(glm::length(craterOffset(c, {0.2f, 0, 1})), 0.1f);
    EXPECT_FLOAT_EQ(glm::length(craterOffset(c, {0, 0.2f, 1})), 0.2f);
    EXPECT_FLOAT_EQ(craterReach(c), 0.4f);
    c.stretch = 1.0f;
    EXPECT_FLOAT_EQ(glm::length(craterOffset(c, {0.2f, 0, 1})), 0.2f);
}

} // namespace
} // namespace dimple
