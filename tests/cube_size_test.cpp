#include "core/cube_size.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace dimple {
namespace {

TEST(CubeSize, ProjectedRadiusMatchesTheTangentCone) {
    // A unit sphere 2 m away subtends asin(1/2) = 30 degrees; at a 90 degree
    // field of view the half-height is tan(45) = 1, so r = tan(30) * 360 px.
    const float r = projectedRadiusPx({0, 0, 2}, {0, 0, 0}, 1.0f, glm::half_pi<float>(), 720);
    EXPECT_NEAR(r, std::tan(glm::radians(30.0f)) * 360.0f, 0.01f);
}

TEST(CubeSize, CameraInsideTheMirrorSeesItEverywhere) {
    EXPECT_EQ(projectedRadiusPx({0, 0, 0.5f}, {0, 0, 0}, 1.0f, 1.0f, 720), 720.0f);
}

TEST(CubeSize, FarMirrorGetsASmallCubeAndNearOneALargeOne) {
    EXPECT_EQ(autoCubeSize(5.0f, 0), kMinAutoCubeSize);
    EXPECT_EQ(autoCubeSize(2000.0f, 0), kMaxAutoCubeSize);
    const int third = autoCubeSize(120.0f, 0); // a mirror a third of 720 px tall
    const float need = kAutoCubeTexelsPerPixel * glm::quarter_pi<float>() * 120.0f;
    EXPECT_GE(third, need);
    EXPECT_LT(third, 2 * need);
}

// The reflection-accuracy scenes' mirror, 86 pixels in radius at 640x360,
// is where two texels a pixel fell short (reflection_accuracy_gltest).
TEST(CubeSize, TheAccuracyScenesMirrorGets512) { EXPECT_EQ(autoCubeSize(86.0f, 0), 512); }

TEST(CubeSize, SizesArePowersOfTwo) {
    for (float r = 1.0f; r < 3000.0f; r *= 1.3f) {
        const int n = autoCubeSize(r, 0);
        EXPECT_EQ(n & (n - 1), 0) << n;
    }
}

TEST(CubeSize, HysteresisHoldsTheSizeNearABoundary) {
    // A need of 256 texels sits at r = 256 / (texels per pixel * pi/4).
    const float boundary = 256.0f / (kAutoCubeTexelsPerPixel * glm::quarter_pi<float>());
    const int up = autoCubeSize(boundary * 1.05f, 0);
    EXPECT_EQ(up, 512);
    // Shrinking back a little does not drop to 256 ...
    EXPECT_EQ(autoCubeSize(boundary * 0.95f, up), 512);
    // ... but well below does.
    EXPECT_EQ(autoCubeSize(boundary * 0.7f, up), 256);
    // Growing a little past 256 does not jump to 512 either.
    EXPECT_EQ(autoCubeSize(boundary * 1.1f, 256), 256);
    EXPECT_EQ(autoCubeSize(boundary * 1.3f, 256), 512);
}

} // namespace
} // namespace dimple
