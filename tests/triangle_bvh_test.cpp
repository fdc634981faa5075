// The reference tracer's triangle BVH: its traversal must find exactly what
// trying every triangle finds, including when the caller turns hits down.

#include "support/triangle_bvh.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace dimple::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Small triangles scattered through a 10 m cube, some overlapping: a soup no
// split plane divides cleanly. Fixed seed: the same soup every run.
std::vector<BvhTriangle> soup(int count) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> where(-5.0, 5.0), offset(-0.6, 0.6);
    std::vector<BvhTriangle> out;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 c(where(rng), where(rng), where(rng));
        out.push_back({c + glm::dvec3(offset(rng), offset(rng), offset(rng)),
                       c + glm::dvec3(offset(rng), offset(rng), offset(rng)),
                       c + glm::dvec3(offset(rng), offset(rng), offset(rng))});
    }
    return out;
}

using Accept = std::function<bool(const TriangleHit&)>;

// Every triangle on its own: no traversal to get wrong.
std::optional<TriangleHit> bruteForce(const std::vector<BvhTriangle>& triangles, glm::dvec3 o, glm::dvec3 d,
                                      const Accept& accept) {
    std::optional<TriangleHit> best;
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        // A one-triangle tree calls it triangle 0: the filter is told its place in the soup.
        const Accept acceptThis = [&](const TriangleHit& h) {
            TriangleHit named = h;
            named.triangle = i;
            return accept(named);
        };
        std::optional<TriangleHit> hit = TriangleBvh({triangles[i]}).nearest(o, d, kInf, acceptThis);
        if (hit && (!best || hit->t < best->t)) best = hit, best->triangle = i;
    }
    return best;
}

TEST(TriangleBvh, FindsWhatTryingEveryTriangleFinds) {
    const std::vector<BvhTriangle> triangles = soup(2000);
    const TriangleBvh bvh(triangles);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> where(-7.0, 7.0);
    const Accept all = [](const TriangleHit&) { return true; };
    // Odd-numbered triangles turned down, as culling or a cut-out would.
    const Accept evenOnly = [](const TriangleHit& h) { return h.triangle % 2 == 0; };
    int hits = 0;
    for (int i = 0; i < 300; ++i) {
        const glm::dvec3 o(where(rng), where(rng), where(rng));
        glm::dvec3 d(where(rng), where(rng), where(rng));
        if (i % 10 == 0) d.x = 0.0; // parallel to a slab: the box test's 0 * inf
        d = glm::normalize(d);
        for (const Accept* accept : {&all, &evenOnly}) {
            const std::optional<TriangleHit> want = bruteForce(triangles, o, d, *accept);
            const std::optional<TriangleHit> got = bvh.nearest(o, d, kInf, *accept);
            ASSERT_EQ(got.has_value(), want.has_value()) << "ray " << i;
            if (!want) continue;
            ++hits;
            EXPECT_EQ(got->triangle, want->triangle) << "ray " << i;
            EXPECT_EQ(got->t, want->t) << "ray " << i;
        }
    }
    EXPECT_GT(hits, 100) << "most rays must meet the soup for this to test anything";
}

TEST(TriangleBvh, StopsAtTMaxAndKnowsTheFront) {
    // Counter-clockwise seen from +Z, at z = 0.
    const TriangleBvh bvh({{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}});
    const Accept all = [](const TriangleHit&) { return true; };
    const std::optional<TriangleHit> front = bvh.nearest({0, 0, 3}, {0, 0, -1}, kInf, all);
    ASSERT_TRUE(front);
    EXPECT_DOUBLE_EQ(front->t, 3.0);
    EXPECT_TRUE(front->front);
    const std::optional<TriangleHit> back = bvh.nearest({0, 0, -2}, {0, 0, 1}, kInf, all);
    ASSERT_TRUE(back);
    EXPECT_FALSE(back->front);
    EXPECT_FALSE(bvh.nearest({0, 0, 3}, {0, 0, -1}, 2.5, all)) << "the triangle is beyond tMax";
    EXPECT_FALSE(bvh.nearest({0, 0, 3}, {0, 0, 1}, kInf, all)) << "behind the origin";
    EXPECT_FALSE(TriangleBvh({}).nearest({0, 0, 3}, {0, 0, -1}, kInf, all));
}

} // namespace
} // namespace dimple::test
