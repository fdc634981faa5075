// Scene files that place glTF files: `"type": "gltf"` objects with their
// keys, defaults and mistakes, each file loaded once however often it is
// named, and the files' lights joining the scene's. The glTF files are made
// here (support/gltf_shapes.h); the loader's own errors are gltf_errors_test's.

#include "scene/gltf_asset.h"
#include "scene/scene_json.h"
#include "support/gltf_shapes.h"
#include "support/temp_dir.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <fstream>

namespace dimple {
namespace {

using test::GltfBuilder;

// A folder holding box.glb (a 1 m box) and the scene files the tests write.
class SceneGltf : public testing::Test {
protected:
    void SetUp() override {
        GltfBuilder b;
        b.addRootNode({{"mesh", test::addBoxMesh(b, glm::vec3(1.0f))}});
        b.write(dir.file("box.glb"), true);
    }

    Result<Scene> parse(const std::string& objects) {
        return parseScene(R"({"objects": [)" + objects + "]}", dir.file("scene.json"));
    }
    Scene parseOk(const std::string& objects) {
        Result<Scene> scene = parse(objects);
        EXPECT_TRUE(scene.ok()) << scene.error().message;
        return scene ? std::move(scene).value() : Scene{};
    }

    test::TempDir dir;
};

TEST_F(SceneGltf, EveryKeyGivesTheValueWritten) {
    const Scene scene = parseOk(R"({"type": "gltf", "path": "box.glb", "position": [1, 2, 3],
        "rotation_deg": [10, 20, 30], "scale": [0.5, 2, 3], "orbit": {"center": [0, 2, 0], "period_s": 6}},
        {"type": "gltf", "path": "box.glb", "scale": 4})");
    ASSERT_EQ(scene.objects.size(), 2u);
    const Object& placed = scene.objects[0];
    EXPECT_EQ(placed.shape, Shape::Model);
    EXPECT_EQ(placed.center, glm::vec3(1, 2, 3));
    EXPECT_EQ(placed.rotationDeg, glm::vec3(10, 20, 30));
    EXPECT_EQ(placed.scale, glm::vec3(0.5f, 2, 3));
    ASSERT_TRUE(placed.orbit.has_value());
    EXPECT_EQ(placed.orbit->center, glm::vec3(0, 2, 0));
    EXPECT_FLOAT_EQ(placed.orbit->periodS, 6);
    EXPECT_EQ(scene.objects[1].scale, glm::vec3(4)) << "one number scales every axis";
    ASSERT_EQ(scene.models.size(), 1u);
    EXPECT_EQ(scene.models[0].path, dir.file("box.glb")) << "resolved against the scene file's folder";
    ASSERT_NE(scene.models[0].asset, nullptr);
    EXPECT_EQ(scene.models[0].asset->instances.size(), 1u);
    EXPECT_EQ(placed.model, 0u);
}

TEST_F(SceneGltf, LeftOutKeysPlaceTheFileAsItIs) {
    const Scene scene = parseOk(R"({"type": "gltf", "path": "box.glb"})");
    ASSERT_EQ(scene.objects.size(), 1u);
    const Object& o = scene.objects[0];
    EXPECT_EQ(o.center, glm::vec3(0.0f));
    EXPECT_EQ(o.rotationDeg, glm::vec3(0.0f));
    EXPECT_EQ(o.scale, glm::vec3(1.0f));
    EXPECT_FALSE(o.orbit.has_value());
    EXPECT_EQ(objectPlacement(o, 0.0), glm::mat4(1.0f));
    EXPECT_EQ(scene.lights.size(), 1u) << "the file has no lights: the scene's own only";
}

// Spelt three ways, the file is one model; a second file is another.
TEST_F(SceneGltf, AFileNamedTwiceIsLoadedOnce) {
    std::filesystem::create_directories(dir.file("sub"));
    std::filesystem::copy_file(dir.file("box.glb"), dir.file("sub/other.glb"));
    const Scene scene = parseOk(R"({"type": "gltf", "path": "box.glb"}, {"type": "gltf", "path": "sub/../box.glb"},
        {"type": "gltf", "path": "sub/other.glb"}, {"type": "box"}, {"type": "gltf", "path": ")" +
                                dir.file("box.glb") + R"("})");
    ASSERT_EQ(scene.models.size(), 2u);
    ASSERT_EQ(scene.objects.size(), 5u);
    EXPECT_EQ(scene.objects[0].model, 0u);
    EXPECT_EQ(scene.objects[1].model, 0u);
    EXPECT_EQ(scene.objects[2].model, 1u);
    EXPECT_EQ(scene.objects[4].model, 0u);
    EXPECT_EQ(scene.models[1].path, dir.file("sub/other.glb"));
}

// Lights a file places join the scene's, where its object places them.
TEST_F(SceneGltf, TheFilesLightsJoinTheScenesWhereTheObjectPlacesThem) {
    GltfBuilder b;
    b.addRootNode({{"mesh", test::addBoxMesh(b, glm::vec3(1.0f))}});
    b.json["extensionsUsed"] = {"KHR_lights_punctual"};
    b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"intensity", glm::pi<float>()}, {"range", 5}}};
    b.addRootNode({{"translation", {0, 1, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.write(dir.file("lamp.gltf"), false);
    const Result<Scene> scene = parseScene(R"({"light": {"direction": [0, -1, 0]}, "objects": [
        {"type": "gltf", "path": "lamp.gltf", "position": [2, 0, 0], "rotation_deg": [0, 0, -90], "scale": 2},
        {"type": "gltf", "path": "lamp.gltf"}]})",
                                           dir.file("scene.json"));
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    ASSERT_EQ(scene->lights.size(), 3u);
    EXPECT_EQ(scene->lights[0].type, LightType::Directional) << "the scene's own light comes first";
    EXPECT_EQ(scene->lights[0].direction, glm::vec3(0, -1, 0));
    // (0, 1, 0) scaled by 2, turned -90 degrees about Z to (2, 0, 0), moved by (2, 0, 0).
    const Light& moved = scene->lights[1];
    EXPECT_EQ(moved.type, LightType::Point);
    EXPECT_LT(glm::distance(moved.position, glm::vec3(4, 0, 0)), 1e-5f);
    EXPECT_FLOAT_EQ(moved.range, 10.0f) << "scaled with the object";
    EXPECT_NEAR(moved.intensity, 1.0f, 1e-6f);
    EXPECT_LT(glm::distance(scene->lights[2].position, glm::vec3(0, 1, 0)), 1e-6f);
    EXPECT_EQ(scene->models.size(), 1u);
}

struct BadGltfObject {
    std::string name;
    std::string object;
    std::string expected; // the message after "DIR/scene.json: "
};

std::vector<BadGltfObject> badObjects() {
    const std::string model = R"(not for a gltf object: its materials and size come from its file)";
    return {
        {"Colour", R"({"type": "gltf", "path": "box.glb", "color": [1, 0, 0]})", "objects[0].color: " + model},
        {"Checker", R"({"type": "gltf", "path": "box.glb", "checker": {}})", "objects[0].checker: " + model},
        {"Unlit", R"({"type": "gltf", "path": "box.glb", "unlit": true})", "objects[0].unlit: " + model},
        {"Size", R"({"type": "gltf", "path": "box.glb", "size": [1, 1, 1]})", "objects[0].size: " + model},
        {"Radius", R"({"type": "gltf", "path": "box.glb", "radius": 1})", "objects[0].radius: " + model},
        {"NoPath", R"({"type": "gltf"})",
         R"(objects[0]: missing "path" (the glTF file, relative to the scene file's folder))"},
        {"PathNotAString", R"({"type": "gltf", "path": 3})", "objects[0].path: expected a file path, got 3"},
        {"PathEmpty", R"({"type": "gltf", "path": ""})", R"(objects[0].path: expected a file path, got "")"},
        {"Centre", R"({"type": "gltf", "path": "box.glb", "center": [0, 0, 0]})",
         R"(objects[0]: unknown key "center" for a gltf)"},
        {"MisspeltPosition", R"({"type": "gltf", "path": "box.glb", "positon": [0, 0, 0]})",
         R"(objects[0]: unknown key "positon" for a gltf (did you mean "position"?))"},
        {"PositionTooShort", R"({"type": "gltf", "path": "box.glb", "position": [0, 0]})",
         "objects[0].position: expected an array of 3 numbers, got an array of 2"},
        {"RotationNotFinite", R"({"type": "gltf", "path": "box.glb", "rotation_deg": [0, 1e999, 0]})",
         "number overflow"},
        {"RotationAString", R"({"type": "gltf", "path": "box.glb", "rotation_deg": "90"})",
         R"(objects[0].rotation_deg: expected an array of 3 numbers, got "90")"},
        {"ScaleZero", R"({"type": "gltf", "path": "box.glb", "scale": 0})", "objects[0].scale: must be > 0, got 0"},
        {"ScaleAxisNegative", R"({"type": "gltf", "path": "box.glb", "scale": [1, -1, 1]})",
         "objects[0].scale[1]: must be > 0, got -1"},
        {"ScaleTwoAxes", R"({"type": "gltf", "path": "box.glb", "scale": [1, 2]})",
         "objects[0].scale: expected an array of 3 numbers, got an array of 2"},
        {"ScaleAString", R"({"type": "gltf", "path": "box.glb", "scale": "big"})",
         R"(objects[0].scale: expected a number or an array of 3 numbers, got "big")"},
        {"OrbitPeriodZero", R"({"type": "gltf", "path": "box.glb", "orbit": {"period_s": 0}})",
         "objects[0].orbit.period_s: must not be 0, got 0"},
    };
}

class SceneGltfBadObject : public SceneGltf, public testing::WithParamInterface<BadGltfObject> {};

TEST_P(SceneGltfBadObject, SaysWhereAndWhatInOneLine) {
    const Result<Scene> scene = parse(GetParam().object);
    ASSERT_FALSE(scene.ok());
    const std::string& message = scene.error().message;
    EXPECT_TRUE(message.starts_with(dir.file("scene.json"))) << message;
    EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Table, SceneGltfBadObject, testing::ValuesIn(badObjects()),
                         [](const testing::TestParamInfo<BadGltfObject>& info) { return info.param.name; });

// A file that will not load names the object, then says what the loader said.
TEST_F(SceneGltf, AFileThatDoesNotLoadIsNamedWithItsObject) {
    const Result<Scene> missing = parse(R"({"type": "box"}, {"type": "gltf", "path": "absent.glb"})");
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(missing.error().message.starts_with(dir.file("scene.json") +
                                                    ": objects[1].path: " + dir.file("absent.glb") + ": cannot read"))
        << missing.error().message;

    std::ofstream(dir.file("broken.glb"), std::ios::binary) << "glTF but not really";
    const Result<Scene> broken = parse(R"({"type": "gltf", "path": "broken.glb"})");
    ASSERT_FALSE(broken.ok());
    EXPECT_TRUE(broken.error().message.starts_with(dir.file("scene.json") +
                                                   ": objects[0].path: " + dir.file("broken.glb") + ": GLB: "))
        << broken.error().message;
    EXPECT_EQ(broken.error().message.find('\n'), std::string::npos);
}

} // namespace
} // namespace dimple
