// A glTF file opened as the whole world (`--scene model.glb`): the model is
// the one object, the view is the file's camera or framed on it, and the
// ball is placed where both it and the model are seen and neither is inside
// the other, for a box looked at and for a room stood in.

#include "core/view_math.h"
#include "scene/gltf_world.h"
#include "support/gltf_shapes.h"
#include "support/temp_dir.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace dimple {
namespace {

using test::GltfBuilder;

// The frames a person sees it in: the default 1280x720, and the narrowest
// the placement promises to fit, a square.
constexpr float kAspects[] = {16.0f / 9.0f, 1.0f};

Scene loadWorld(const GltfBuilder& b, int cameraIndex = -1) {
    test::TempDir dir;
    const std::string path = dir.file("world.glb");
    b.write(path, true);
    Result<Scene> scene = loadGltfWorld(path, cameraIndex);
    EXPECT_TRUE(scene.ok()) << (scene ? "" : scene.error().message);
    return scene ? std::move(scene).value() : Scene{};
}

// Whether the whole sphere is inside the camera's view at this aspect.
bool wholeInFrame(const Camera& camera, Sphere s, float aspect) {
    const glm::mat4 viewProj = perspectiveInfinite(glm::radians(camera.fovYDeg), aspect, 0.05f) *
                               lookAlong(camera.position, camera.target - camera.position);
    const Frustum frustum = frustumOf(viewProj);
    for (int i = 0; i < 5; ++i) // the sides and the near plane; the far one is at infinity
        if (glm::dot(glm::vec3(frustum.planes[std::size_t(i)]), s.center) + frustum.planes[std::size_t(i)].w < s.radius)
            return false;
    return true;
}

// The angle between the directions from the camera to two points.
float angleBetween(const Camera& camera, glm::vec3 a, glm::vec3 b) {
    return std::acos(
        std::clamp(glm::dot(glm::normalize(a - camera.position), glm::normalize(b - camera.position)), -1.0f, 1.0f));
}

// How far p is outside an axis-aligned box (0 inside it).
float distanceOutside(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
    return glm::length(glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f)));
}

TEST(GltfWorld, TheFileIsTheOneObjectUnderTheDemosSkyAndLight) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, glm::vec3(1.0f))}});
    const Scene scene = loadWorld(b);
    ASSERT_EQ(scene.objects.size(), 1u) << "none of the demo's objects";
    EXPECT_EQ(scene.objects[0].shape, Shape::Model);
    EXPECT_EQ(scene.objects[0].center, glm::vec3(0.0f));
    EXPECT_EQ(scene.objects[0].scale, glm::vec3(1.0f));
    ASSERT_EQ(scene.models.size(), 1u);
    ASSERT_NE(scene.models[0].asset, nullptr);
    EXPECT_EQ(scene.models[0].asset->instances.size(), 1u);
    const Scene demo = demoScene();
    EXPECT_EQ(scene.sky.top, demo.sky.top);
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].direction, demo.lights[0].direction);
    EXPECT_EQ(scene.mirrors[0].reflections, demo.mirrors[0].reflections);
}

// No camera in the file: the view is framed on the model, and the ball,
// beside it, hides none of it.
TEST(GltfWorld, ABoxWithoutACameraIsFramedWithTheBallBesideIt) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, glm::vec3(1.0f))}, {"translation", {3, 0.5, -2}}});
    const Scene scene = loadWorld(b);
    const Camera& camera = scene.camera;
    const glm::vec3 lo(2.5f, 0.0f, -2.5f), hi(3.5f, 1.0f, -1.5f), centre = 0.5f * (lo + hi);
    EXPECT_LT(glm::distance(camera.target, centre), 1e-5f) << "framed on the box's centre";
    const MirrorDesc& ball = scene.mirrors[0];
    EXPECT_GT(ball.radius, 0.1f) << "big enough to see beside a 1 m box";
    EXPECT_GT(distanceOutside(ball.center, lo, hi), ball.radius) << "clear of the box";
    EXPECT_GT(distanceOutside(camera.position, lo, hi), 0.0f) << "the camera outside the box";
    for (float aspect : kAspects) {
        SCOPED_TRACE(aspect);
        EXPECT_TRUE(wholeInFrame(camera, {centre, 0.5f * glm::distance(lo, hi)}, aspect)) << "the whole box";
        EXPECT_TRUE(wholeInFrame(camera, {ball.center, ball.radius}, aspect)) << "the whole ball";
    }
    // The ball covers no part of the box: no point of the box's surface (a
    // grid on each face, finer than any gap that would matter) is inside
    // the ball's disc on screen.
    const float ballAngle = std::asin(ball.radius / glm::distance(camera.position, ball.center));
    float nearest = glm::pi<float>();
    for (int axis = 0; axis < 3; ++axis)
        for (float side : {0.0f, 1.0f})
            for (int i = 0; i <= 10; ++i)
                for (int j = 0; j <= 10; ++j) {
                    glm::vec3 t;
                    t[axis] = side;
                    t[(axis + 1) % 3] = float(i) / 10.0f;
                    t[(axis + 2) % 3] = float(j) / 10.0f;
                    nearest = std::min(nearest, angleBetween(camera, ball.center, lo + t * (hi - lo)));
                }
    EXPECT_GT(nearest, ballAngle);
}

// The file's camera inside a room: the ball floats in the room before it,
// touching no wall, floor or ceiling, and whole in view.
TEST(GltfWorld, ARoomAroundTheCameraHoldsTheBallInFreeSpace) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, {10, 4, 10}, true)}, {"translation", {0, 2, 0}}});
    test::addCamera(b, 0.8f, {1, 1.6f, 3});
    const Scene scene = loadWorld(b);
    const Camera& camera = scene.camera;
    EXPECT_EQ(camera.position, glm::vec3(1, 1.6f, 3));
    EXPECT_NEAR(camera.fovYDeg, glm::degrees(0.8f), 1e-4f);
    const glm::vec3 view = glm::normalize(camera.target - camera.position);
    EXPECT_LT(glm::distance(view, glm::vec3(0, 0, -1)), 1e-6f) << "the node's -Z";

    const MirrorDesc& ball = scene.mirrors[0];
    EXPECT_GT(ball.radius, 0.2f) << "big enough to see in a 10 m room";
    // Inside the room, with every wall, the floor and the ceiling farther off than its radius.
    const glm::vec3 lo(-5, 0, -5), hi(5, 4, 5);
    const glm::vec3 clear = glm::min(ball.center - lo, hi - ball.center);
    EXPECT_GT(std::min({clear.x, clear.y, clear.z}), ball.radius)
        << "ball at " << ball.center.x << ", " << ball.center.y << ", " << ball.center.z;
    EXPECT_GT(glm::distance(camera.position, ball.center), ball.radius) << "the camera outside the ball";
    for (float aspect : kAspects) {
        SCOPED_TRACE(aspect);
        EXPECT_TRUE(wholeInFrame(camera, {ball.center, ball.radius}, aspect));
    }
    // Off the centre of the view, which stays on the room.
    const float ballAngle = std::asin(ball.radius / glm::distance(camera.position, ball.center));
    EXPECT_GT(angleBetween(camera, ball.center, camera.position + view), ballAngle);
}

// The file's camera looking at a box from close by: half-way to the box
// along its line, the ball is before it and clear of it.
TEST(GltfWorld, ABoxSeenByTheFilesCameraHasTheBallClearOfIt) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, {4, 2, 1})}});
    test::addCamera(b, 0.6f, {0, 0, 3});
    const Scene scene = loadWorld(b);
    const MirrorDesc& ball = scene.mirrors[0];
    const glm::vec3 lo(-2, -1, -0.5f), hi(2, 1, 0.5f);
    EXPECT_GT(ball.radius, 0.1f);
    EXPECT_GT(distanceOutside(ball.center, lo, hi), ball.radius);
    EXPECT_GT(ball.center.z, 0.5f + ball.radius) << "between the camera and the box";
    for (float aspect : kAspects) EXPECT_TRUE(wholeInFrame(scene.camera, {ball.center, ball.radius}, aspect));
}

// At a field of view this wide the share of the frame alone would push the
// ball past a square frame's right edge; the frame's sides hold it in.
TEST(GltfWorld, AWideCameraStillSeesTheWholeBall) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, {10, 4, 10}, true)}, {"translation", {0, 2, 0}}});
    test::addCamera(b, 2.0f, {0, 1.6f, 4});
    const Scene scene = loadWorld(b);
    const MirrorDesc& ball = scene.mirrors[0];
    EXPECT_GT(ball.radius, 0.2f);
    for (float aspect : kAspects) EXPECT_TRUE(wholeInFrame(scene.camera, {ball.center, ball.radius}, aspect));
}

TEST(GltfWorld, CameraIndexPicksAnotherCameraAndOnePastThemIsAnError) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, glm::vec3(1.0f))}});
    test::addCamera(b, 0.8f, {0, 0, 5});
    const float h = std::sqrt(0.5f); // 90 degrees about +Y: the camera's -Z turns to -X
    test::addCamera(b, 0.5f, {5, 0, 0}, {0, h, 0, h});
    EXPECT_EQ(loadWorld(b).camera.position, glm::vec3(0, 0, 5)) << "the first by default";
    const Scene second = loadWorld(b, 1);
    EXPECT_EQ(second.camera.position, glm::vec3(5, 0, 0));
    EXPECT_LT(glm::distance(glm::normalize(second.camera.target - second.camera.position), glm::vec3(-1, 0, 0)), 1e-6f);
    EXPECT_NEAR(second.camera.fovYDeg, glm::degrees(0.5f), 1e-4f);

    test::TempDir dir;
    b.write(dir.file("two.glb"), true);
    const Result<Scene> past = loadGltfWorld(dir.file("two.glb"), 2);
    ASSERT_FALSE(past.ok());
    EXPECT_EQ(past.error().message, "--camera-index 2: " + dir.file("two.glb") + " has 2 perspective cameras, 0 to 1");
    GltfBuilder none;
    none.addRootNode({{"mesh", test::addBoxMesh(none, glm::vec3(1.0f))}});
    none.write(dir.file("none.glb"), true);
    const Result<Scene> noCamera = loadGltfWorld(dir.file("none.glb"), 0);
    ASSERT_FALSE(noCamera.ok());
    EXPECT_EQ(noCamera.error().message, "--camera-index 0: " + dir.file("none.glb") + " has no perspective cameras");
}

TEST(GltfWorld, TheFilesLightsReplaceTheDemoLightInTheScenesUnits) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, glm::vec3(1.0f))}});
    b.json["extensionsUsed"] = {"KHR_lights_punctual"};
    b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"color", {0.214041f, 1, 0}}, {"intensity", glm::pi<float>() * 2}, {"range", 7}},
        {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.25}, {"outerConeAngle", 0.5}}}}};
    b.addRootNode({{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.addRootNode({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    const Scene scene = loadWorld(b);
    ASSERT_EQ(scene.lights.size(), 2u) << "the demo's sun is gone";
    const Light& point = scene.lights[0];
    EXPECT_EQ(point.type, LightType::Point);
    EXPECT_EQ(point.position, glm::vec3(1, 2, 3));
    // Linear 0.214041 is sRGB 0.5 (IEC 61966-2-1), to the curve's float rounding.
    EXPECT_NEAR(point.color.r, 0.5f, 1e-4f);
    EXPECT_NEAR(point.color.g, 1.0f, 1e-6f);
    EXPECT_NEAR(point.intensity, 2.0f, 1e-6f) << "candela / pi";
    EXPECT_FLOAT_EQ(point.range, 7.0f);
    const Light& spot = scene.lights[1];
    EXPECT_EQ(spot.type, LightType::Spot);
    EXPECT_LT(glm::distance(spot.direction, glm::vec3(0, 0, -1)), 1e-6f);
    EXPECT_NEAR(spot.innerConeDeg, glm::degrees(0.25f), 1e-4f);
    EXPECT_NEAR(spot.outerConeDeg, glm::degrees(0.5f), 1e-4f);
}

TEST(GltfWorld, GltfPathsAreKnownByTheirExtensionInAnyCase) {
    for (const char* path : {"a.glb", "b/c.gltf", "MODEL.GLB", "x.GlTf"}) EXPECT_TRUE(isGltfPath(path)) << path;
    for (const char* path : {"a.json", "glb", "a.glb.json", "a.gl", "", "a.gltf2"})
        EXPECT_FALSE(isGltfPath(path)) << path;
}

} // namespace
} // namespace dimple
