// Where a crater lands in the normal map: the padding that keeps UV borders
// crack-free, the two rectangles at the u wrap, and a cost that follows the
// crater's size rather than the map's.

#include "scene/mesh.h"
#include "sim/crater_footprint.h"
#include "sim/crater_profile.h"
#include "support/fine_sphere.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace dimple {
namespace {

Crater craterFacing(glm::vec3 direction, float radius = 0.15f) {
    const glm::vec3 n = glm::normalize(direction);
    return {n, n, radius, 0.04f, glm::normalize(glm::cross(n, glm::vec3(0.3f, 0.5f, 0.7f))), 1.0f};
}

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

bool inside(glm::vec2 q, const glm::vec2 (&t)[3]) {
    const float s = cross2(t[1] - t[0], t[2] - t[0]) > 0.0f ? 1.0f : -1.0f;
    for (int i = 0; i < 3; ++i)
        if (s * cross2(t[(i + 1) % 3] - t[i], q - t[i]) < 0.0f) return false;
    return true;
}

TEST(PadTriangle, CoversEveryTexelABilinearLookupCanRead) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coordinate(0.0f, 20.0f);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int tried = 0;
    while (tried < 200) {
        const glm::vec2 p[3] = {{coordinate(random), coordinate(random)},
                                {coordinate(random), coordinate(random)},
                                {coordinate(random), coordinate(random)}};
        // Slivers make long spikes that prove nothing about coverage.
        if (std::abs(cross2(p[1] - p[0], p[2] - p[0])) < 20.0f) continue;
        ++tried;
        glm::vec3 w[3];
        ASSERT_TRUE(padTriangle(p, w));
        glm::vec2 padded[3];
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(w[i].x + w[i].y + w[i].z, 1.0f, 1e-5f);
            padded[i] = w[i].x * p[0] + w[i].y * p[1] + w[i].z * p[2];
        }
        // A lookup at any point of the triangle reads texels whose centres
        // lie less than a texel away in x and in y.
        for (int k = 0; k < 300; ++k) {
            float a = unit(random), b = unit(random);
            if (a + b > 1.0f) a = 1.0f - a, b = 1.0f - b;
            const glm::vec2 at = p[0] + a * (p[1] - p[0]) + b * (p[2] - p[0]);
            const glm::vec2 texel = at + glm::vec2(unit(random), unit(random)) * 1.998f - 0.999f;
            EXPECT_TRUE(inside(texel, padded)) << "triangle " << tried;
        }
    }
}

TEST(PadTriangle, RefusesATriangleWithNoArea) {
    const glm::vec2 p[3] = {{0, 0}, {1, 1}, {2, 2}};
    glm::vec3 w[3];
    EXPECT_FALSE(padTriangle(p, w));
}

TEST(CraterFootprint, OnTheEquatorIsOneSmallRectangleAroundTheCentre) {
    // +Z is u = 0.5, v = 0.5.
    const CraterFootprint fp = craterFootprint(test::fineSphereBvh(), craterFacing({0, 0, 1}), {1024, 512});
    ASSERT_EQ(fp.rects.size(), 1u);
    const TexelRect r = fp.rects[0];
    EXPECT_LT(r.x, 512);
    EXPECT_GT(r.x + r.width, 512);
    EXPECT_LT(r.y, 256);
    EXPECT_GT(r.y + r.height, 256);
    EXPECT_LT(r.texels(), 1024 * 512 / 100);
    EXPECT_EQ(fp.vertices.size() % 3, 0u);
    EXPECT_GT(fp.vertices.size(), 0u);
}

// Padding is for texels no triangle owns, beyond a UV border: a crater in the
// middle of the map needs none, and shading its texels twice would double
// its cost. At a pole and across the seam the footprint meets the map's
// edges, and the triangles there are padded.
TEST(CraterFootprint, PadsOnlyTrianglesOnAUvBorder) {
    const auto padded = [](glm::vec3 d) {
        return craterFootprint(test::fineSphereBvh(), craterFacing(d), {1024, 512}).paddedVertices;
    };
    EXPECT_EQ(padded({0, 0, 1}), 0u);
    EXPECT_GT(padded({0, 1, 0}), 0u);
    EXPECT_GT(padded({0, 0, -1}), 0u);
}

TEST(CraterFootprint, AcrossTheSeamIsARectangleOnEachSide) {
    // -Z is where u wraps from 1 to 0.
    const CraterFootprint fp = craterFootprint(test::fineSphereBvh(), craterFacing({0, 0, -1}), {1024, 512});
    ASSERT_EQ(fp.rects.size(), 2u);
    const TexelRect west = fp.rects[0], east = fp.rects[1];
    EXPECT_EQ(west.x, 0);
    EXPECT_EQ(east.x + east.width, 1024);
    // The crater reaches 0.15 radians each way, 24 texels of this map's
    // 1024 around; the bounds add their triangles' slack, but a half of the
    // wrap must not grow toward the whole map.
    EXPECT_LT(west.width, 60);
    EXPECT_LT(east.width, 60);
}

TEST(CraterFootprint, AtAPoleCoversTheTopRowsOnly) {
    const CraterFootprint fp = craterFootprint(test::fineSphereBvh(), craterFacing({0, 1, 0}), {1024, 512});
    ASSERT_EQ(fp.rects.size(), 2u);
    int lowest = 512;
    for (const TexelRect& r : fp.rects) {
        EXPECT_EQ(r.y + r.height, 512);
        lowest = std::min(lowest, r.y);
    }
    // 0.15 rad of latitude is 0.15 / pi of the height, 25 rows, plus padding.
    EXPECT_GT(lowest, 512 - 40);
    EXPECT_EQ(std::min(fp.rects[0].x, fp.rects[1].x), 0);
    EXPECT_EQ(std::max(fp.rects[0].x + fp.rects[0].width, fp.rects[1].x + fp.rects[1].width), 1024);
}

TEST(CraterFootprint, GrowsWithTheMapOnlyAsTheCraterDoes) {
    const Crater crater = craterFacing({0.5f, 0.3f, 0.8f});
    const auto texels = [&](glm::ivec2 size) {
        long long total = 0;
        for (const TexelRect& r : craterFootprint(test::fineSphereBvh(), crater, size).rects) total += r.texels();
        return double(total);
    };
    // Sixteen times the texels: the rectangles grow sixteen-fold too (the
    // padding is a texel wide at either size, so the smaller map's share is
    // a little larger), never toward the whole map.
    const double small = texels({1024, 512}), large = texels({4096, 2048});
    EXPECT_GT(large / small, 12.0);
    EXPECT_LT(large / small, 16.5);
    EXPECT_LT(large, 4096.0 * 2048.0 / 100.0);
}

// What the stamp may write: a texel centre inside a drawn triangle whose
// interpolated point lies within the crater's reach. Every one must be in a
// rectangle (the scissor and the undo record), on a coarse and a fine map,
// where a triangle spans many craters' widths and the rectangles are cut to
// the crater rather than the triangles.
TEST(CraterFootprint, RectanglesHoldEveryTexelTheStampCanWrite) {
    for (const glm::ivec2 map : {glm::ivec2(512, 256), glm::ivec2(4096, 2048)}) {
        for (glm::vec3 d : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(0, -1, 0), glm::vec3(0.7f, 0.7f, -0.1f),
                            glm::vec3(0.1f, 0.98f, 0.1f)}) {
            const Crater crater = craterFacing(d);
            const CraterFootprint fp = craterFootprint(test::fineSphereBvh(), crater, map);
            const glm::vec2 size(map);
            int written = 0;
            for (std::size_t i = 0; i < fp.vertices.size(); i += 3) {
                const Vertex* v = &fp.vertices[i];
                const glm::vec2 t[3] = {v[0].uv * size, v[1].uv * size, v[2].uv * size};
                const float area = cross2(t[1] - t[0], t[2] - t[0]);
                const glm::ivec2 lo = glm::max(glm::ivec2(glm::floor(glm::min(t[0], glm::min(t[1], t[2])))), 0);
                const glm::ivec2 hi = glm::min(glm::ivec2(glm::ceil(glm::max(t[0], glm::max(t[1], t[2])))), map);
                for (int y = lo.y; y < hi.y; ++y) {
                    for (int x = lo.x; x < hi.x; ++x) {
                        const glm::vec2 q(float(x) + 0.5f, float(y) + 0.5f);
                        if (!inside(q, t)) continue;
                        const float b1 = cross2(q - t[0], t[2] - t[0]) / area;
                        const float b2 = cross2(t[1] - t[0], q - t[0]) / area;
                        const glm::vec3 p = (1.0f - b1 - b2) * v[0].position + b1 * v[1].position + b2 * v[2].position;
                        if (glm::distance(p, crater.center) >= craterReach(crater)) continue;
                        ++written;
                        const bool held = std::any_of(fp.rects.begin(), fp.rects.end(), [&](const TexelRect& r) {
                            return x >= r.x && y >= r.y && x < r.x + r.width && y < r.y + r.height;
                        });
                        ASSERT_TRUE(held) << "texel " << x << "," << y << " of the crater at " << d.x << "," << d.y
                                          << "," << d.z << " on the " << map.x << "-wide map";
                    }
                }
            }
            EXPECT_GT(written, 0);
        }
    }
}

TEST(CraterFootprint, MissingTheMeshTouchesNothing) {
    const Crater far{{0, 0, 5}, {0, 0, 1}, 0.15f, 0.04f, {1, 0, 0}, 1.0f};
    const CraterFootprint fp = craterFootprint(test::fineSphereBvh(), far, {1024, 512});
    EXPECT_TRUE(fp.rects.empty());
    EXPECT_TRUE(fp.vertices.empty());
}

} // namespace
} // namespace dimple
