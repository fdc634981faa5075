#include "render/draw_items.h"

#include "render/frame.h"
#include "render/shapes.h"

#include <gtest/gtest.h>

namespace dimple::render {
namespace {

// A 90-degree view from the origin along -Z, 512 pixels tall.
View lookingDownMinusZ() {
    return makeView({0, 0, 0}, lookAlong({0, 0, 0}, {0, 0, -1}), perspectiveInfinite(glm::radians(90.0f), 1.0f, 0.1f),
                    0, 512);
}

ViewDraws builtinDraws() {
    std::vector<MeshLevels> levels;
    for (LevelledMesh& m : builtinMeshes()) levels.push_back(std::move(m.levels));
    return ViewDraws(std::move(levels));
}

InstanceDraw at(std::uint32_t mesh, glm::vec3 p, float radius = 0.5f, bool doubleSided = false) {
    return {mesh, doubleSided, {p, radius}};
}

// Whatever their materials, instances of one mesh are one draw: the draw
// count follows meshes, not objects.
TEST(ViewDraws, OneMeshIsOneDrawHoweverManyInstances) {
    ViewDraws draws = builtinDraws();
    std::vector<InstanceDraw> instances;
    for (int i = 0; i < 100; ++i) instances.push_back(at(kBoxMesh, {float(i % 10) - 5, float(i / 10) - 5, -20}));
    const View view = lookingDownMinusZ();
    draws.build(instances, view, {&view.frustum, 1});
    ASSERT_EQ(draws.items().size(), 1u);
    EXPECT_EQ(draws.items()[0].mesh, kBoxMesh);
    EXPECT_EQ(draws.items()[0].count, 100u);
    EXPECT_EQ(draws.visible().size(), 100u);
}

TEST(ViewDraws, ItemsComeInMeshOrderAndKeepTheFramesOrderWithin) {
    ViewDraws draws = builtinDraws();
    const std::vector<InstanceDraw> instances = {
        at(kSphereMesh, {0, 0, -3}),
        at(kBoxMesh, {1, 0, -5}),
        at(kPlaneMesh, {0, -1, -5}, 1.0f, true),
        at(kBoxMesh, {-1, 0, -5}),
        at(kBoxMesh, {0, 1, -5}, 0.5f, true),
    };
    const View view = lookingDownMinusZ();
    draws.build(instances, view, {&view.frustum, 1});
    const std::vector<DrawItem>& items = draws.items();
    ASSERT_EQ(items.size(), 4u);
    EXPECT_EQ(items[0].mesh, kPlaneMesh);
    EXPECT_TRUE(items[0].doubleSided);
    EXPECT_EQ(items[1].mesh, kBoxMesh);
    EXPECT_FALSE(items[1].doubleSided);
    EXPECT_EQ(items[2].mesh, kBoxMesh);
    EXPECT_TRUE(items[2].doubleSided) << "culling is a draw's state: a two-sided box is a draw of its own";
    EXPECT_EQ(items[3].mesh, kSphereMesh);
    EXPECT_EQ(draws.visible(), (std::vector<std::uint32_t>{2, 1, 3, 4, 0}));
    for (std::size_t i = 1; i < items.size(); ++i)
        EXPECT_EQ(items[i].firstInstance, items[i - 1].firstInstance + items[i - 1].count);
}

TEST(ViewDraws, OnlyInstancesInAViewAreDrawn) {
    ViewDraws draws = builtinDraws();
    const std::vector<InstanceDraw> instances = {at(kBoxMesh, {0, 0, 5}), at(kBoxMesh, {0, 0, -5}),
                                                 at(kBoxMesh, {5, 0, 0})};
    const View ahead = lookingDownMinusZ();
    draws.build(instances, ahead, {&ahead.frustum, 1});
    EXPECT_EQ(draws.visible(), (std::vector<std::uint32_t>{1})) << "behind and beside the view are culled";
    const View right = makeView({0, 0, 0}, lookAlong({0, 0, 0}, {1, 0, 0}),
                                perspectiveInfinite(glm::radians(90.0f), 1.0f, 0.1f), 0, 512);
    const Frustum both[] = {ahead.frustum, right.frustum};
    draws.build(instances, ahead, both);
    EXPECT_EQ(draws.visible(), (std::vector<std::uint32_t>{1, 2})) << "seen by either view";
}

// A mirrored instance needs the other winding to face front, which is a
// draw's state: its own item, after the mesh's counter-clockwise one.
TEST(ViewDraws, MirroredInstancesAreAnItemOfTheirOwn) {
    ViewDraws draws = builtinDraws();
    std::vector<InstanceDraw> instances = {at(kBoxMesh, {0, 0, -5}), at(kBoxMesh, {1, 0, -5}),
                                           at(kBoxMesh, {-1, 0, -5})};
    instances[1].mirrored = true;
    const View view = lookingDownMinusZ();
    draws.build(instances, view, {&view.frustum, 1});
    ASSERT_EQ(draws.items().size(), 2u);
    EXPECT_FALSE(draws.items()[0].mirrored);
    EXPECT_EQ(draws.items()[0].count, 2u);
    EXPECT_TRUE(draws.items()[1].mirrored);
    EXPECT_EQ(draws.visible(), (std::vector<std::uint32_t>{0, 2, 1}));
}

// Blending depends on order: blended instances come after every opaque
// one, one item each, the farthest from the eye first.
TEST(ViewDraws, BlendedInstancesComeLastFarthestFirst) {
    ViewDraws draws = builtinDraws();
    std::vector<InstanceDraw> instances = {at(kBoxMesh, {0, 0, -3}), at(kSphereMesh, {0, 0, -9}),
                                           at(kBoxMesh, {0, 0, -6}), at(kPlaneMesh, {0, -1, -5}, 1.0f, true)};
    instances[0].blended = instances[1].blended = instances[2].blended = true;
    const View view = lookingDownMinusZ();
    draws.build(instances, view, {&view.frustum, 1});
    ASSERT_EQ(draws.items().size(), 4u);
    EXPECT_FALSE(draws.items()[0].blended);
    for (std::size_t i = 1; i < 4; ++i) {
        EXPECT_TRUE(draws.items()[i].blended);
        EXPECT_EQ(draws.items()[i].count, 1u);
    }
    EXPECT_EQ(draws.visible(), (std::vector<std::uint32_t>{3, 1, 2, 0}));
}

// The view's focal length is 256 pixels per unit of tangent: a 0.5 m sphere
// 2 m away is 64 pixels in radius, 5 m away 25.6, 20 m away 6.4, which
// fall on either side of the sphere's 48 and 12 pixel levels.
TEST(ViewDraws, SpheresThatCoverFewPixelsTakeCoarserLevels) {
    ViewDraws draws = builtinDraws();
    const std::vector<InstanceDraw> instances = {at(kSphereMesh, {0, 0, -20}), at(kSphereMesh, {0, 0, -5}),
                                                 at(kSphereMesh, {0, 0, -2}), at(kBoxMesh, {0, 0, -200})};
    const View view = lookingDownMinusZ();
    draws.build(instances, view, {&view.frustum, 1});
    ASSERT_EQ(draws.items().size(), 4u);
    EXPECT_EQ(draws.items()[0].mesh, kBoxMesh);
    EXPECT_EQ(draws.items()[0].lod, 0u) << "a box has one level";
    for (std::uint32_t lod = 0; lod < 3; ++lod) {
        const DrawItem& item = draws.items()[1 + lod];
        EXPECT_EQ(item.mesh, kSphereMesh);
        EXPECT_EQ(item.lod, lod);
        EXPECT_EQ(draws.visible()[item.firstInstance], 2 - lod);
    }
}

} // namespace
} // namespace dimple::render
