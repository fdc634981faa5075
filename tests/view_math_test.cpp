#include "core/view_math.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <optional>
#include <random>

namespace dimple {
namespace {

constexpr glm::ivec2 kViewport{1280, 720};

glm::mat4 camera(glm::vec3 eye, glm::vec3 forward) {
    return perspectiveInfinite(glm::radians(60.0f), float(kViewport.x) / float(kViewport.y), 0.05f) *
           lookAlong(eye, forward);
}

// Where a point lands, in pixels, or nothing behind the eye.
std::optional<glm::vec2> pixelOf(const glm::mat4& viewProj, glm::vec3 p) {
    const glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
    if (clip.w <= 0.0f) return std::nullopt;
    return (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(kViewport);
}

bool holds(const PixelRect& r, glm::ivec2 pixel) {
    return pixel.x >= r.x && pixel.x < r.x + r.width && pixel.y >= r.y && pixel.y < r.y + r.height;
}

// What the mirror's reuse copies must hold every pixel the sphere covers,
// or a reused frame loses part of the ball; and it must stay near the
// sphere's own outline, or the copy costs as much as shading.
TEST(PixelBounds, HoldEveryPixelOfTheSphereAndLittleMore) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::normal_distribution<float> normal;
    const glm::mat4 viewProj = camera({0, 1.6f, 6}, {0, -0.1f, -1});
    int wholeInView = 0;
    for (int trial = 0; trial < 200; ++trial) {
        // At least three radii from the eye, as a mirror in a scene is.
        const Sphere s{{4.0f * unit(rng), 1.0f + 2.0f * unit(rng), -2.5f + 2.5f * unit(rng)},
                       0.2f + 0.8f * (unit(rng) + 1.0f)};
        const PixelRect r = pixelBounds(viewProj, s, kViewport);
        glm::vec2 lo(INFINITY), hi(-INFINITY);
        for (int i = 0; i < 2000; ++i) {
            const glm::vec3 d = glm::normalize(glm::vec3(normal(rng), normal(rng), normal(rng)));
            const auto px = pixelOf(viewProj, s.center + s.radius * d);
            ASSERT_TRUE(px) << "the trials keep the spheres in front of the eye";
            const glm::ivec2 pixel(glm::floor(*px));
            if (pixel.x < 0 || pixel.y < 0 || pixel.x >= kViewport.x || pixel.y >= kViewport.y) continue;
            EXPECT_TRUE(holds(r, pixel)) << "trial " << trial << ": pixel " << pixel.x << "," << pixel.y;
            lo = glm::min(lo, *px);
            hi = glm::max(hi, *px);
        }
        // Tightness, for spheres wholly in view (clipped, the sampled extent
        // can be a sliver while the box's corners still reach in). A box's
        // corners project outside its sphere's outline, the more the nearer
        // the sphere: at three radii, within half as much again, plus the
        // pixel of margin each way.
        const bool inView =
            lo.x >= 1.0f && lo.y >= 1.0f && hi.x <= float(kViewport.x) - 1.0f && hi.y <= float(kViewport.y) - 1.0f;
        if (!inView) continue;
        ++wholeInView;
        const glm::vec2 extent = hi - lo;
        EXPECT_LE(r.width, 1.5f * extent.x + 4.0f) << "trial " << trial;
        EXPECT_LE(r.height, 1.5f * extent.y + 4.0f) << "trial " << trial;
    }
    EXPECT_GT(wholeInView, 20) << "too few trials checked the bounds' tightness";
}

// Beside the eye, in view, and reaching behind the eye's plane: projecting
// the corners behind it would flip them across the view, so the bounds give up.
TEST(PixelBounds, SphereReachingBehindTheEyeGetsTheWholeViewport) {
    const glm::mat4 viewProj = camera({0, 0, 0}, {0, 0, -1});
    const Sphere beside{{1.5f, 0, -0.4f}, 1.0f};
    ASSERT_GT(glm::length(beside.center), beside.radius) << "the eye is outside";
    EXPECT_EQ(pixelBounds(viewProj, beside, kViewport), (PixelRect{0, 0, kViewport.x, kViewport.y}));
}

TEST(PixelBounds, SphereOutsideTheViewGetsNothing) {
    const glm::mat4 viewProj = camera({0, 0, 0}, {0, 0, -1});
    const PixelRect r = pixelBounds(viewProj, {{30, 0, -5}, 1.0f}, kViewport);
    EXPECT_EQ(r.width * r.height, 0);
}

TEST(PixelRectUnion, HoldsBothAndAnEmptyOneAddsNothing) {
    const PixelRect a{2, 3, 4, 5}, b{10, 1, 2, 2};
    EXPECT_EQ(unite(a, b), (PixelRect{2, 1, 10, 7}));
    EXPECT_EQ(unite(b, a), unite(a, b));
    EXPECT_EQ(unite(a, PixelRect{}), a);
    EXPECT_EQ(unite(PixelRect{}, b), b);
    EXPECT_EQ(unite(PixelRect{50, 50, 0, 3}, a), a) << "no width: empty, wherever it is";
}

} // namespace
} // namespace dimple
