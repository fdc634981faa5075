// Generated tangent frames (scene/tangents.h): MikkTSpace's conventions on
// shapes whose right answer is known, and the UV overlap a mirror warns of.

#include "scene/tangents.h"
#include "scene/uv_overlap.h"
#include "support/mirror_shapes.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace dimple {
namespace {

float angleDeg(glm::vec3 a, glm::vec3 b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

TEST(Tangents, OnAUvSphereTheyPointEastAsTheAnalyticFrameDoes) {
    // makeUvSphere's tangents are exact: east, handedness +1. A generated
    // one averages its facets' dP/du, each tilted from east by the facet's
    // diagonal; facets either side cancel the tilt, so away from the poles
    // (where the facets fan out) and the seam it lands within 1 degree. The
    // seam's vertices have different UVs either side, so they do not weld
    // and each sees one side's facets: within half a facet's 7.5 degrees.
    const Mesh exact = makeUvSphere(48, 24);
    Mesh generated = exact;
    for (Vertex& v : generated.vertices) v.tangent = glm::vec4(0.0f);
    generateTangents(generated);
    ASSERT_EQ(generated.vertices.size(), exact.vertices.size()) << "one handedness throughout: nothing splits";
    float worst = 0.0f, worstOnSeam = 0.0f;
    for (std::size_t i = 0; i < exact.vertices.size(); ++i) {
        const Vertex& v = generated.vertices[i];
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f) << "perpendicular to the normal";
        EXPECT_EQ(v.tangent.w, 1.0f);
        if (std::abs(v.position.y) > 0.9f) continue;
        const float off = angleDeg(glm::vec3(v.tangent), glm::vec3(exact.vertices[i].tangent));
        float& slot = v.uv.x == 0.0f || v.uv.x == 1.0f ? worstOnSeam : worst;
        slot = std::max(slot, off);
    }
    EXPECT_LT(worst, 1.0f);
    EXPECT_LT(worstOnSeam, 3.75f);
}

// Two squares side by side in space, sharing an edge, with the second's UVs
// mirrored across it (a symmetric model's two halves sharing one island).
Mesh mirroredPair() {
    Mesh mesh;
    const glm::vec3 n(0, 0, 1);
    const auto add = [&](glm::vec3 p, glm::vec2 uv) {
        mesh.vertices.push_back({p, n, glm::vec4(0.0f), uv});
        return std::uint32_t(mesh.vertices.size() - 1);
    };
    // The shared edge's vertices, x = 0, are one set for both squares.
    const std::uint32_t b0 = add({0, 0, 0}, {1, 0}), b1 = add({0, 1, 0}, {1, 1});
    const std::uint32_t l0 = add({-1, 0, 0}, {0, 0}), l1 = add({-1, 1, 0}, {0, 1});
    const std::uint32_t r0 = add({1, 0, 0}, {0, 0}), r1 = add({1, 1, 0}, {0, 1});
    mesh.indices = {l0, b0, b1, l0, b1, l1, b0, r0, r1, b0, r1, b1};
    return mesh;
}

TEST(Tangents, WhereHandednessDiffersTheVertexSplitsAndEachSideKeepsItsOwnFrame) {
    Mesh mesh = mirroredPair();
    generateTangents(mesh);
    EXPECT_EQ(mesh.vertices.size(), 8u) << "the two shared vertices, once per handedness";
    for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
        const bool left = t < 2;
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = mesh.vertices[mesh.indices[3 * t + std::size_t(k)]];
            // u runs +x on the left square and -x on the right; v runs +y on both.
            EXPECT_LT(angleDeg(glm::vec3(v.tangent), left ? glm::vec3(1, 0, 0) : glm::vec3(-1, 0, 0)), 1e-3f);
            EXPECT_EQ(v.tangent.w, left ? 1.0f : -1.0f);
            const glm::vec3 bitangent = v.tangent.w * glm::cross(v.normal, glm::vec3(v.tangent));
            EXPECT_LT(angleDeg(bitangent, glm::vec3(0, 1, 0)), 1e-3f) << "the bitangent is dP/dv on both sides";
        }
    }
}

TEST(Tangents, CornersWeighByTheirAngle) {
    // A fan of three triangles around one vertex, two thin ones with
    // tangent +x and one wide one with tangent +y (its UVs turned a quarter):
    // by count +x would win two to one; by angle the wide one does.
    Mesh mesh;
    const glm::vec3 n(0, 0, 1);
    const auto add = [&](glm::vec3 p, glm::vec2 uv) {
        mesh.vertices.push_back({p, n, glm::vec4(0.0f), uv});
        return std::uint32_t(mesh.vertices.size() - 1);
    };
    const float thin = glm::radians(10.0f), wide = glm::radians(160.0f);
    const auto at = [](float a) { return glm::vec3(std::cos(a), std::sin(a), 0.0f); };
    // Each triangle keeps its own copies so that its UVs can differ; the
    // centre is welded by value: same position, normal and UV.
    const auto triangle = [&](float from, float to, bool turned) {
        const glm::vec3 a = at(from), b = at(to);
        const auto uvOf = [turned](glm::vec3 p) { return turned ? glm::vec2(p.y, -p.x) : glm::vec2(p.x, p.y); };
        mesh.indices.insert(mesh.indices.end(), {add({0, 0, 0}, {0, 0}), add(a, uvOf(a)), add(b, uvOf(b))});
    };
    triangle(0.0f, thin, false);
    triangle(thin, 2.0f * thin, false);
    triangle(2.0f * thin, 2.0f * thin + wide, true);
    generateTangents(mesh);
    const glm::vec3 t = mesh.vertices[mesh.indices[0]].tangent;
    EXPECT_EQ(t, glm::vec3(mesh.vertices[mesh.indices[6]].tangent)) << "one welded frame at the centre";
    // Expected: normalize(20 deg * x + 160 deg * y).
    EXPECT_LT(angleDeg(t, glm::vec3(20.0f, 160.0f, 0.0f)), 0.5f);
}

TEST(Tangents, ATriangleWithoutUvAreaStillGetsAFramePerpendicularToItsNormal) {
    Mesh mesh;
    const glm::vec3 n = glm::normalize(glm::vec3(1, 2, 3));
    for (glm::vec3 p : {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)})
        mesh.vertices.push_back({p, n, glm::vec4(0.0f), {0.5f, 0.5f}});
    mesh.indices = {0, 1, 2};
    generateTangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), n), 0.0f, 1e-5f);
    }
}

TEST(UvOverlap, AnAtlasOfSeparateIslandsHasNoneAndStackedIslandsOverlapWhollyOrInPart) {
    EXPECT_EQ(uvOverlapFraction(makeUvSphere(96, 48)), 0.0f) << "neighbours share edges, never cells";
    EXPECT_EQ(uvOverlapFraction(test::roundedBox(glm::vec3(1.0f), 0.2f, 8)), 0.0f);
    // The mirrored pair shares one island: all of it is used twice.
    EXPECT_NEAR(uvOverlapFraction(mirroredPair()), 1.0f, 0.01f);
    // A square, and a second island stacked on half of it.
    Mesh half;
    const glm::vec3 n(0, 0, 1);
    const auto quad = [&](glm::vec2 lo, glm::vec2 hi, float x) {
        const auto base = std::uint32_t(half.vertices.size());
        for (glm::vec2 uv : {lo, glm::vec2(hi.x, lo.y), hi, glm::vec2(lo.x, hi.y)})
            half.vertices.push_back({glm::vec3(uv + x, 0.0f), n, glm::vec4(0.0f), uv});
        half.indices.insert(half.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    };
    quad({0.0f, 0.0f}, {0.5f, 0.5f}, 0.0f);
    quad({0.25f, 0.0f}, {0.5f, 0.5f}, 2.0f);
    // Covered: the first square (0.25); twice: the second (0.125): a half.
    EXPECT_NEAR(uvOverlapFraction(half), 0.5f, 0.01f);
}

} // namespace
} // namespace dimple
