#include "scene/mesh_lod.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

namespace dimple {
namespace {

TEST(MeshLod, CoarserLevelsHaveFewerTrianglesOnTheSameVertices) {
    const Mesh sphere = makeUvSphere(48, 24);
    const std::array<float, 2> ratios{0.25f, 0.06f};
    const LodMesh lod = buildLods(sphere, ratios);
    ASSERT_EQ(lod.lods.size(), 3u);
    EXPECT_EQ(lod.lods[0].count, sphere.indices.size());
    EXPECT_EQ(lod.mesh.vertices.size(), sphere.vertices.size());
    for (std::size_t i = 1; i < lod.lods.size(); ++i) {
        EXPECT_LT(lod.lods[i].count, lod.lods[i - 1].count);
        EXPECT_GT(lod.lods[i].count, 0u);
        EXPECT_EQ(lod.lods[i].count % 3, 0u);
        // Within a factor of two of the aim: the simplifier may stop early
        // where the seam and poles lock vertices.
        EXPECT_LT(lod.lods[i].count, 2.0f * ratios[i - 1] * float(sphere.indices.size()) + 3.0f);
        for (std::uint32_t k = 0; k < lod.lods[i].count; ++k)
            EXPECT_LT(lod.mesh.indices[lod.lods[i].first + k], lod.mesh.vertices.size());
    }
}

// The coarse sphere stands in for distant spheres in the capture: a hole
// would show the sky through it, a flipped face would be culled away.
TEST(MeshLod, SimplifiedSphereStaysClosedOrientedAndRound) {
    const LodMesh lod = buildLods(makeUvSphere(48, 24), std::array<float, 1>{0.06f});
    ASSERT_EQ(lod.lods.size(), 2u);
    const IndexRange r = lod.lods[1];
    ASSERT_GT(r.count, 0u);
    // The UV sphere repeats positions along its seam and at its poles (one
    // vertex per UV); welded by position, those are one corner.
    std::map<std::array<long, 3>, int> welded;
    std::vector<int> corner(lod.mesh.vertices.size());
    for (std::size_t i = 0; i < corner.size(); ++i) {
        const glm::vec3 p = lod.mesh.vertices[i].position * 1e5f;
        corner[i] =
            welded
                .emplace(std::array<long, 3>{std::lround(p.x), std::lround(p.y), std::lround(p.z)}, int(welded.size()))
                .first->second;
    }
    std::map<std::pair<int, int>, int> directedEdges;
    double volume = 0.0;
    int faces = 0;
    for (std::uint32_t t = 0; t < r.count; t += 3) {
        const std::uint32_t* tri = &lod.mesh.indices[r.first + t];
        const int a = corner[tri[0]], b = corner[tri[1]], c = corner[tri[2]];
        if (a == b || b == c || c == a) continue; // collapsed at a pole: draws nothing
        ++faces;
        for (const auto& edge : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) ++directedEdges[edge];
        const glm::vec3 pa = lod.mesh.vertices[tri[0]].position, pb = lod.mesh.vertices[tri[1]].position,
                        pc = lod.mesh.vertices[tri[2]].position;
        volume += glm::dot(pa, glm::cross(pb, pc)) / 6.0;
    }
    ASSERT_GE(faces, 8);
    // Closed and consistently wound: each edge is walked once each way.
    for (const auto& [edge, n] : directedEdges) {
        EXPECT_EQ(n, 1) << "edge " << edge.first << "-" << edge.second << " walked " << n << " times one way";
        EXPECT_EQ(directedEdges.count({edge.second, edge.first}), 1u)
            << "edge " << edge.first << "-" << edge.second << " has one side only: a hole";
    }
    // Outward (positive volume), and no cruder than the octahedron inscribed
    // in the same sphere (volume 4/3, against the sphere's 4.19).
    EXPECT_GT(volume, 4.0 / 3.0);
    EXPECT_LT(volume, 4.0 / 3.0 * 3.14159266) << "inscribed: never more than the sphere";
}

} // namespace
} // namespace dimple
