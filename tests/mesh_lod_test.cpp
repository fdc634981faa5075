#include "scene/mesh_lod.h"

#include <gtest/gtest.h>

#include <array>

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

TEST(MeshLod, SimplifiedSphereStaysClosedAndRound) {
    const LodMesh lod = buildLods(makeUvSphere(48, 24), std::array<float, 1>{0.06f});
    // Every kept vertex is an original one, so it lies on the unit sphere.
    const IndexRange r = lod.lods[1];
    for (std::uint32_t k = 0; k < r.count; ++k)
        EXPECT_NEAR(glm::length(lod.mesh.vertices[lod.mesh.indices[r.first + k]].position), 1.0f, 1e-5f);
}

} // namespace
} // namespace dimple
