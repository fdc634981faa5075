// Picking the mirror with a world-space ray: where Space puts a crater and
// where `--crater X,Y,Z` does. Hits, misses, grazing rays, an origin inside,
// and a mirror that has moved and grown.

#include "scene/mesh.h"
#include "sim/picking.h"
#include "support/fine_sphere.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace dimple {
namespace {

const MeshBvh& bvh() { return test::fineSphereBvh(); }

// The 128x64 polygon dips below the unit sphere by at most
// 1 - cos(theta / 2), theta the quad diagonal's angle (see mesh_bvh_test):
// about 6e-4. Positions agree with the sphere to within that.
constexpr float kChordal = 6.1e-4f;

const glm::mat4 kIdentity(1.0f);
// The demo's ball moved and scaled: centre (2, 1, -3), radius 1.5.
const glm::mat4 kMoved = glm::scale(glm::translate(glm::mat4(1.0f), {2, 1, -3}), glm::vec3(1.5f));

TEST(PickMirror, HitsTheNearSideHeadOn) {
    const auto hit = pickMirror(bvh(), {{0, 0, 5}, {0, 0, -1}}, kIdentity);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 4.0f, kChordal);
    EXPECT_NEAR(hit->position.z, 1.0f, kChordal);
    EXPECT_GT(hit->normal.z, 0.9999f);
}

TEST(PickMirror, AnswersInObjectSpaceForAMovedMirror) {
    // t stays in units of the world direction: 10 - (-3 + 1.5) from z = 10.
    const auto hit = pickMirror(bvh(), {{2, 1, 10}, {0, 0, -1}}, kMoved);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 11.5f, 1.5f * kChordal);
    EXPECT_NEAR(hit->position.z, 1.0f, kChordal);
    EXPECT_NEAR(glm::length(hit->position), 1.0f, kChordal);
    EXPECT_GT(hit->normal.z, 0.9999f);
}

TEST(PickMirror, MissesBesideAndBehind) {
    // Just outside the sphere, which the polygon lies within.
    EXPECT_FALSE(pickMirror(bvh(), {{1.001f, 0, 5}, {0, 0, -1}}, kIdentity));
    EXPECT_FALSE(pickMirror(bvh(), {{0, 0, 5}, {0, 0, 1}}, kIdentity));
    EXPECT_FALSE(pickMirror(bvh(), {{2, 1, 10}, {0, 0, -1}}, glm::translate(kMoved, {1.01f, 0, 0})));
}

TEST(PickMirror, GrazingRayHitsNearTheSilhouette) {
    // Inside the polygon's inscribed sphere (1 - kChordal), so it must hit;
    // the normal there is nearly perpendicular to the ray.
    const auto hit = pickMirror(bvh(), {{0.999f, 0.001f, 5}, {0, 0, -1}}, kIdentity);
    ASSERT_TRUE(hit);
    EXPECT_LT(std::abs(hit->normal.z), 0.1f);
    EXPECT_GT(hit->normal.x, 0.99f);
    EXPECT_NEAR(hit->position.x, 0.999f, 1e-6f);
}

TEST(PickMirror, GrazingRaysAlongTheSeamAndOverThePoleAreWatertight) {
    // The seam's duplicated vertices share positions bit for bit, so rays
    // through the shared edges cannot slip between the two copies.
    for (float x : {-0.5f, -0.1f, 0.0f, 0.1f, 0.5f})
        EXPECT_TRUE(pickMirror(bvh(), {{x, 0.3f, -5}, {0, 0, 1}}, kIdentity)) << x;
    EXPECT_TRUE(pickMirror(bvh(), {{0, 5, 0}, {0, -1, 0}}, kIdentity));
    EXPECT_TRUE(pickMirror(bvh(), {{0, -5, 0}, {0, 1, 0}}, kIdentity));
}

TEST(PickMirror, FromInsideSeesNothing) {
    // The mirror pass culls back faces: a camera inside sees no mirror, so
    // Space there must not dent it.
    EXPECT_FALSE(pickMirror(bvh(), {{0, 0, 0}, {0, 0, 1}}, kIdentity));
    EXPECT_FALSE(pickMirror(bvh(), {{0.2f, -0.3f, 0.5f}, {1, 1, 1}}, kIdentity));
    EXPECT_FALSE(pickMirror(bvh(), {{2, 1, -3}, {0, 1, 0}}, kMoved));
}

TEST(PickMirror, DegenerateRaysNeverHit) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(pickMirror(bvh(), {{0, 0, 5}, {0, 0, 0}}, kIdentity));
    EXPECT_FALSE(pickMirror(bvh(), {{0, 0, 5}, {nan, 0, -1}}, kIdentity));
    EXPECT_FALSE(pickMirror(bvh(), {{0, 0, INFINITY}, {0, 0, -1}}, kIdentity));
}

// Space picks among the scene's mirrors: with one, that one, and a miss is none.
TEST(PickNearestMirror, AListOfOneGivesMirrorZeroWhereItsOwnPickWould) {
    const MirrorBody mirrors[] = {{bvh(), kMoved}};
    const Ray ray{{2, 1, 10}, {0, 0, -1}};
    const auto pick = pickNearestMirror(mirrors, ray);
    ASSERT_TRUE(pick);
    EXPECT_EQ(pick->mirror, 0u);
    EXPECT_EQ(pick->hit.t, pickMirror(bvh(), ray, kMoved)->t);
    EXPECT_FALSE(pickNearestMirror(mirrors, {{2, 1, 10}, {0, 0, 1}}));
}

struct CentreCase {
    const char* name;
    glm::vec3 direction;
};

class PickFromCentre : public ::testing::TestWithParam<CentreCase> {};

TEST_P(PickFromCentre, FindsWhereTheDirectionLeavesTheSurface) {
    const glm::vec3 d = glm::normalize(GetParam().direction);
    for (const glm::mat4& model : {kIdentity, kMoved}) {
        const auto hit = pickFromCentre(bvh(), GetParam().direction * 3.0f, model);
        ASSERT_TRUE(hit);
        EXPECT_NEAR(glm::length(hit->position - d), 0.0f, 2.0f * kChordal);
        EXPECT_GT(glm::dot(hit->normal, d), 0.999f);
    }
}

INSTANTIATE_TEST_SUITE_P(Directions, PickFromCentre,
                         ::testing::Values(CentreCase{"front", {0, 0, 1}}, CentreCase{"seam", {0, 0, -1}},
                                           CentreCase{"north_pole", {0, 1, 0}}, CentreCase{"south_pole", {0, -1, 0}},
                                           CentreCase{"oblique", {0.3f, -0.5f, 0.2f}}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(PickFromCentre, ZeroDirectionFindsNothing) { EXPECT_FALSE(pickFromCentre(bvh(), {0, 0, 0}, kIdentity)); }

TEST(CraterAt, ConvertsMetresToBallRadii) {
    const MirrorHit hit{1.0f, {0, 1, 0}, {0, 1, 0}};
    const Crater c = craterAt(hit, 0.15f, 0.04f, 1.5f);
    EXPECT_FLOAT_EQ(c.radius, 0.1f);
    EXPECT_FLOAT_EQ(c.depth, 0.04f / 1.5f);
    EXPECT_EQ(c.center, hit.position);
    EXPECT_FLOAT_EQ(c.stretch, 1.0f);
    EXPECT_NEAR(glm::length(c.along), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(c.along, c.normal), 0.0f, 1e-6f);
}

} // namespace
} // namespace dimple
