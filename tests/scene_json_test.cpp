#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace dimple {
namespace {

namespace fs = std::filesystem;

// ---- Bad input: each mistake gives one line that says where and what ----

struct BadScene {
    std::string name;
    std::string text;
    std::string expected; // a fragment of the message
};

// An object with one field, as a scene file would hold it.
std::string oneObject(const std::string& fields) { return R"({"objects": [{)" + fields + "}]}"; }

std::vector<BadScene> badScenes() {
    return {
        // Broken JSON: LINE:COL is where the parser stopped.
        // The words after "syntax error" are the JSON library's, and may change with it.
        {"EmptyText", "", "scene.json:1:1: syntax error"},
        {"TrailingComma", R"({"camera": {"fov_y_deg": 60,}})", "scene.json:1:29: syntax error"},
        {"MissingCommaOnLineThree", "{\n  \"sky\": {\n    \"top\": [0.1 0.2, 0.3]\n  }\n}",
         "scene.json:3:19: syntax error"},
        {"TextAfterTheScene", "{} x", "scene.json:1:4: syntax error"},
        {"NewlineInsideAString", "{\"x\": \"a\nb\"}", "scene.json:1:9: syntax error"},
        {"IllFormedUtf8", "{\"ball\": {\"normal_map\": \"\xff\"}}", "scene.json:1:26: syntax error"},
        {"NumberTooLargeForADouble", R"({"ball": {"radius": 1e999}})", "scene.json:1:21: number overflow"},
        {"NestingDeeperThan64", std::string(65, '['), "scene.json:1:65: nesting deeper than 64"},
        {"NestingCountedAcrossLines", "{\"a\":\n" + std::string(70, '{'), "scene.json:2:64: nesting deeper than 64"},

        // The shape of the document.
        {"TopLevelIsAnArray", "[]", "scene.json: the top level must be an object, got an array of 0"},
        {"UnknownTopLevelKey", R"({"cameras": {}})", R"(scene.json: unknown key "cameras")"},
        {"UnknownCameraKey", R"({"camera": {"fov": 50}})", R"(scene.json: camera: unknown key "fov")"},
        {"UnknownOrbitKey", oneObject(R"("type": "box", "orbit": {"speed": 1})"),
         R"(objects[0].orbit: unknown key "speed")"},
        // A misspelt key is named with the key it is nearest to.
        {"MisspeltBallKey", R"({"ball": {"raduis": 1}})",
         R"(scene.json: ball: unknown key "raduis" (did you mean "radius"?))"},
        {"MisspeltSection", R"({"cameras": {}})", R"(unknown key "cameras" (did you mean "camera"?))"},
        {"MisspeltObjectKey", oneObject(R"("type": "sphere", "colour": [1, 1, 1])"),
         R"(objects[0]: unknown key "colour" for a sphere (did you mean "color"?))"},
        // A key written twice is a syntax error too: LINE:COL is where the second one opens.
        {"KeyWrittenTwice", oneObject(R"("type": "sphere", "radius": 1, "radius": 2)"),
         R"(scene.json:1:46: objects[0]: duplicate key "radius")"},
        {"SectionWrittenTwice", R"({"sky": {}, "sky": {}})", R"(scene.json:1:13: duplicate key "sky")"},
        {"KeyWrittenTwiceOnLineFour", "{\n  \"ball\": {\n    \"radius\": 1,\n    \"radius\" : 2\n  }\n}",
         R"(scene.json:4:5: ball: duplicate key "radius")"},
        // Strings that are values, and keys that hold brackets and escaped quotes, are not counted as keys.
        {"KeyWrittenTwiceAfterTrickyStrings",
         R"({"ball": {"normal_map": "a\": {", "reflections": "centre"}, "x\"y{": 1, "ball": {}})",
         R"(scene.json:1:73: duplicate key "ball")"},
        {"SectionIsAnArray", R"({"sky": [1]})", "scene.json: sky: expected an object, got an array of 1"},
        {"ObjectsIsAnObject", R"({"objects": {}})", "scene.json: objects: expected an array, got an object"},
        {"ObjectIsANumber", R"({"objects": [5]})", "scene.json: objects[0]: expected an object, got 5"},

        // Wrong JSON types and vector lengths.
        {"StringForANumber", R"({"camera": {"fov_y_deg": "wide"}})",
         R"(camera.fov_y_deg: expected a number, got "wide")"},
        {"BooleanForANumber", R"({"light": {"ambient": true}})", "light.ambient: expected a number, got true"},
        {"NullForANumber", R"({"ball": {"tint": null}})", "ball.tint: expected a number, got null"},
        {"ObjectForAVector", R"({"camera": {"position": {"x": 1}}})",
         "camera.position: expected an array of 3 numbers, got an object"},
        {"VectorTooShort", R"({"camera": {"position": [0, 1]}})",
         "camera.position: expected an array of 3 numbers, got an array of 2"},
        {"StringInsideAVector", R"({"camera": {"position": [0, "1", 2]}})",
         R"(camera.position[1]: expected a number, got "1")"},
        {"NumberForABoolean", oneObject(R"("type": "box", "unlit": 1)"),
         "objects[0].unlit: expected true or false, got 1"},
        {"LongStringIsShortened", R"({"camera": {"fov_y_deg": "abcdefghijklmnopqrstuvwxyz0123456789"}})",
         R"(got "abcdefghijklmnopqrstuvwxyz012345...")"},
        {"FiniteButTooLargeForAFloat", R"({"ball": {"radius": 1e300}})",
         "ball.radius: 1e+300 is past the largest number a scene holds"},

        // Camera, sky, light, ball.
        {"FovZero", R"({"camera": {"fov_y_deg": 0}})", "camera.fov_y_deg: must be in (0, 180), got 0"},
        {"FovStraightAngle", R"({"camera": {"fov_y_deg": 180}})", "camera.fov_y_deg: must be in (0, 180), got 180"},
        {"TargetAtThePosition", R"({"camera": {"position": [1, 2, 3], "target": [1, 2, 3]}})",
         "camera.target: must differ from camera.position, got [1, 2, 3]"},
        {"SkyColourAboveOne", R"({"sky": {"top": [0.5, 1.5, 0.5]}})", "sky.top[1]: must be in [0, 1], got 1.5"},
        {"LightWithNoDirection", R"({"light": {"direction": [0, 0, 0]}})",
         "light.direction: must not be zero, got [0, 0, 0]"},
        {"LightColourAboveOne", R"({"light": {"color": [2, 1, 1]}})", "light.color[0]: must be in [0, 1], got 2"},
        {"AmbientAboveOne", R"({"light": {"ambient": 1.5}})", "light.ambient: must be in [0, 1], got 1.5"},
        {"BallRadiusZero", R"({"ball": {"radius": 0}})", "ball.radius: must be > 0, got 0"},
        {"ReflectanceAboveOne", R"({"ball": {"reflectance": 1.1}})", "ball.reflectance: must be in [0, 1], got 1.1"},
        {"TintNegative", R"({"ball": {"tint": -1}})", "ball.tint: must be >= 0, got -1"},
        {"NormalMapNotAString", R"({"ball": {"normal_map": 5}})", "ball.normal_map: expected a file path, got 5"},
        {"NormalMapEmpty", R"({"ball": {"normal_map": ""}})", R"(ball.normal_map: expected a file path, got "")"},
        {"ReflectionsUnknown", R"({"ball": {"reflections": "middle"}})",
         R"(ball.reflections: expected "centre" (or "center") or "corrected", got "middle")"},
        {"ReflectionsNotAString", R"({"ball": {"reflections": 1}})",
         R"(ball.reflections: expected "centre" (or "center") or "corrected", got 1)"},

        // Objects.
        {"ObjectWithoutType", oneObject(R"("radius": 1)"), R"(objects[0]: missing "type")"},
        {"ObjectOfUnknownType", oneObject(R"("type": "cone")"),
         R"(objects[0].type: expected "plane", "box", "sphere" or "gltf", got "cone")"},
        {"ObjectTypeNotAString", oneObject(R"("type": 3)"),
         R"(objects[0].type: expected "plane", "box", "sphere" or "gltf", got 3)"},
        {"NegativeSphereRadius", R"({"objects": [{"type": "box"}, {"type": "box"}, {"type": "sphere", "radius": -1}]})",
         "scene.json: objects[2].radius: must be > 0, got -1"},
        {"FlatBox", oneObject(R"("type": "box", "size": [1, 0, 1])"), "objects[0].size[1]: must be > 0, got 0"},
        {"BoxWithTwoExtents", oneObject(R"("type": "box", "size": [1, 1])"),
         "objects[0].size: expected an array of 3 numbers, got an array of 2"},
        {"PlaneWithThreeExtents", oneObject(R"("type": "plane", "size": [1, 1, 1])"),
         "objects[0].size: expected an array of 2 numbers, got an array of 3"},
        {"PlaneWithNegativeExtent", oneObject(R"("type": "plane", "size": [10, -10])"),
         "objects[0].size[1]: must be > 0, got -10"},
        {"ObjectColourNegative", oneObject(R"("type": "box", "color": [-0.1, 0, 0])"),
         "objects[0].color[0]: must be in [0, 1], got -0.1"},
        {"RadiusOnABox", oneObject(R"("type": "box", "radius": 1)"), R"(objects[0]: unknown key "radius" for a box)"},
        {"SizeOnASphere", oneObject(R"("type": "sphere", "size": [1, 1, 1])"),
         R"(objects[0]: unknown key "size" for a sphere)"},
        {"CheckerOnABox", oneObject(R"("type": "box", "checker": {})"),
         "objects[0].checker: only a plane can have one, not a box"},
        {"CheckerSizeZero", oneObject(R"("type": "plane", "checker": {"size": 0})"),
         "objects[0].checker.size: must be > 0, got 0"},
        {"CheckerColourAboveOne", oneObject(R"("type": "plane", "checker": {"color": [1, 1, 3]})"),
         "objects[0].checker.color[2]: must be in [0, 1], got 3"},
        {"OrbitPeriodZero", oneObject(R"("type": "box", "orbit": {"period_s": 0})"),
         "objects[0].orbit.period_s: must not be 0, got 0"},
        {"OrbitAxisZero", oneObject(R"("type": "box", "orbit": {"axis": [0, 0, 0]})"),
         "objects[0].orbit.axis: must not be zero, got [0, 0, 0]"},
    };
}

class SceneJsonBadInput : public testing::TestWithParam<BadScene> {};

TEST_P(SceneJsonBadInput, SaysWhereAndWhatInOneLine) {
    const Result<Scene> scene = parseScene(GetParam().text, "scene.json");
    ASSERT_FALSE(scene.ok());
    const std::string& message = scene.error().message;
    EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
    EXPECT_TRUE(message.starts_with("scene.json")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Table, SceneJsonBadInput, testing::ValuesIn(badScenes()),
                         [](const testing::TestParamInfo<BadScene>& info) { return info.param.name; });

// ---- Good input ----

Scene parseOk(const std::string& text, const std::string& source = "scene.json") {
    Result<Scene> scene = parseScene(text, source);
    EXPECT_TRUE(scene.ok()) << scene.error().message;
    return scene.ok() ? std::move(scene).value() : Scene{};
}

void expectVec(glm::vec3 actual, glm::vec3 expected) {
    EXPECT_FLOAT_EQ(actual.x, expected.x);
    EXPECT_FLOAT_EQ(actual.y, expected.y);
    EXPECT_FLOAT_EQ(actual.z, expected.z);
}

// Everything in a scene but its objects, as a test expects it.
struct Settings {
    glm::vec3 cameraPosition, cameraTarget;
    float fovYDeg;
    glm::vec3 skyTop, skyBottom, lightDirection, lightColor;
    float ambient;
    glm::vec3 ballCenter;
    float radius, reflectance, tint;
    std::string normalMap;
    ReflectionMode reflections;
};

void expectSettings(const Scene& scene, const Settings& s) {
    expectVec(scene.camera.position, s.cameraPosition);
    expectVec(scene.camera.target, s.cameraTarget);
    EXPECT_FLOAT_EQ(scene.camera.fovYDeg, s.fovYDeg);
    expectVec(scene.sky.top, s.skyTop);
    expectVec(scene.sky.bottom, s.skyBottom);
    ASSERT_EQ(scene.lights.size(), 1u);
    expectVec(scene.lights[0].direction, s.lightDirection);
    expectVec(scene.lights[0].color, s.lightColor);
    EXPECT_FLOAT_EQ(scene.ambient, s.ambient);
    expectVec(scene.mirrors[0].center, s.ballCenter);
    EXPECT_FLOAT_EQ(scene.mirrors[0].radius, s.radius);
    EXPECT_FLOAT_EQ(scene.mirrors[0].reflectance, s.reflectance);
    EXPECT_FLOAT_EQ(scene.mirrors[0].tint, s.tint);
    EXPECT_EQ(scene.mirrors[0].normalMap, s.normalMap);
    EXPECT_EQ(scene.mirrors[0].reflections, s.reflections);
}

// The README's table of defaults, written out: compared with the code's own
// initialisers instead, a changed default would agree with itself.
const Settings kDocumentedDefaults{.cameraPosition = {0, 1.6f, 6},
                                   .cameraTarget = {0, 1, 0},
                                   .fovYDeg = 60,
                                   .skyTop = {0.35f, 0.55f, 0.9f},
                                   .skyBottom = {0.9f, 0.9f, 0.85f},
                                   .lightDirection = {-0.4f, -1, -0.3f},
                                   .lightColor = {1, 1, 1},
                                   .ambient = 0.25f,
                                   .ballCenter = {0, 1, 0},
                                   .radius = 1,
                                   .reflectance = 1,
                                   .tint = 1,
                                   .normalMap = "",
                                   .reflections = ReflectionMode::Corrected};

TEST(SceneJson, FullExampleGivesTheValuesWritten) {
    const Scene scene = parseOk(R"({
      "camera": { "position": [0, 1.6, 6], "target": [0, 1, 0], "fov_y_deg": 50 },
      "sky":    { "top": [0.35, 0.55, 0.9], "bottom": [0.9, 0.9, 0.85] },
      "light":  { "direction": [-0.4, -1, -0.3], "color": [1, 0.9, 0.8], "ambient": 0.3 },
      "ball":   { "center": [0, 1.5, 0], "radius": 1.25, "reflectance": 0.75, "normal_map": "dimples.png",
                  "tint": 0.5, "reflections": "centre" },
      "objects": [
        { "type": "plane",  "center": [0, 0, 0], "size": [20, 30], "color": [0.8, 0.8, 0.8],
          "checker": { "color": [0.2, 0.2, 0.2], "size": 2 } },
        { "type": "box",    "center": [2.5, 0.5, 0], "size": [1, 2, 3], "color": [0.9, 0.2, 0.2], "unlit": true },
        { "type": "sphere", "center": [-2, 0.6, 1], "radius": 0.6, "color": [0.2, 0.8, 0.3],
          "orbit": { "center": [0, 0.6, 0], "axis": [0, 1, 0], "period_s": 12 } }
      ]
    })");
    // What the file says, where it differs from the defaults.
    Settings written = kDocumentedDefaults;
    written.fovYDeg = 50;
    written.lightColor = {1, 0.9f, 0.8f};
    written.ambient = 0.3f;
    written.ballCenter = {0, 1.5f, 0};
    written.radius = 1.25f;
    written.reflectance = 0.75f;
    written.tint = 0.5f;
    written.normalMap = "dimples.png";
    written.reflections = ReflectionMode::Centre;
    expectSettings(scene, written);

    ASSERT_EQ(scene.objects.size(), 3u);
    const Object& plane = scene.objects[0];
    EXPECT_EQ(plane.shape, Shape::Plane);
    expectVec(plane.size, {20, 0, 30}); // [x extent, z extent]
    ASSERT_TRUE(plane.checker.has_value());
    expectVec(plane.checker->color, {0.2f, 0.2f, 0.2f});
    EXPECT_FLOAT_EQ(plane.checker->size, 2);
    EXPECT_FALSE(plane.orbit.has_value());

    const Object& box = scene.objects[1];
    EXPECT_EQ(box.shape, Shape::Box);
    expectVec(box.center, {2.5f, 0.5f, 0});
    expectVec(box.size, {1, 2, 3});
    expectVec(box.color, {0.9f, 0.2f, 0.2f});
    EXPECT_TRUE(box.unlit);

    const Object& sphere = scene.objects[2];
    EXPECT_EQ(sphere.shape, Shape::Sphere);
    EXPECT_FLOAT_EQ(sphere.radius, 0.6f);
    EXPECT_FALSE(sphere.unlit);
    ASSERT_TRUE(sphere.orbit.has_value());
    expectVec(sphere.orbit->center, {0, 0.6f, 0});
    expectVec(sphere.orbit->axis, {0, 1, 0});
    EXPECT_FLOAT_EQ(sphere.orbit->periodS, 12);
}

// The scene's keys say "center"; its values take that spelling as well as "centre".
TEST(SceneJson, ReflectionsTakeBothSpellingsOfCentre) {
    for (const char* spelling : {"centre", "center"}) {
        SCOPED_TRACE(spelling);
        const Scene scene = parseOk(std::string(R"({"ball": {"reflections": ")") + spelling + R"("}})");
        EXPECT_EQ(scene.mirrors[0].reflections, ReflectionMode::Centre);
    }
}

// Nothing near: a guess would read as the program's word for what was meant.
TEST(SceneJson, UnknownKeyFarFromEveryKnownOneGetsNoSuggestion) {
    for (const char* text : {R"({"camera": {"fov": 50}})", R"({"objects": [{"type": "box", "orbit": {"speed": 1}}]})",
                             R"({"ball": {"x": 1}})"}) {
        const Result<Scene> scene = parseScene(text, "scene.json");
        ASSERT_FALSE(scene.ok()) << text;
        EXPECT_EQ(scene.error().message.find("did you mean"), std::string::npos) << scene.error().message;
    }
}

TEST(SceneJson, EmptySceneTakesTheDocumentedDefaultsAndHasNoObjects) {
    const Scene scene = parseOk("{}");
    expectSettings(scene, kDocumentedDefaults);
    EXPECT_TRUE(scene.objects.empty()); // missing "objects" means none, not the demo's
}

// And the demo scene is the empty scene's settings with objects added.
TEST(SceneJson, TheDemoSceneHasTheDocumentedSettings) {
    const Scene demo = demoScene(), empty = parseOk("{}");
    expectVec(demo.camera.position, empty.camera.position);
    expectVec(demo.camera.target, empty.camera.target);
    expectVec(demo.sky.top, empty.sky.top);
    expectVec(demo.mirrors[0].center, empty.mirrors[0].center);
    EXPECT_FLOAT_EQ(demo.mirrors[0].radius, empty.mirrors[0].radius);
    EXPECT_FALSE(demo.objects.empty());
}

TEST(SceneJson, MissingKeysInsideASectionKeepTheirDefaults) {
    const Scene scene = parseOk(R"({"camera": {"fov_y_deg": 45}, "ball": {"radius": 2}})");
    EXPECT_FLOAT_EQ(scene.camera.fovYDeg, 45);
    expectVec(scene.camera.position, {0, 1.6f, 6});
    expectVec(scene.camera.target, {0, 1, 0});
    EXPECT_FLOAT_EQ(scene.mirrors[0].radius, 2);
    expectVec(scene.mirrors[0].center, {0, 1, 0});
    EXPECT_FLOAT_EQ(scene.mirrors[0].reflectance, 1);
}

TEST(SceneJson, ObjectDefaultsDependOnTheShape) {
    const Scene scene = parseOk(R"({"objects": [{"type": "plane"}, {"type": "box"}, {"type": "sphere"},
        {"type": "plane", "checker": {}, "orbit": {}}]})");
    ASSERT_EQ(scene.objects.size(), 4u);
    for (const Object& object : scene.objects) {
        expectVec(object.center, {0, 0, 0});
        expectVec(object.color, {0.8f, 0.8f, 0.8f});
        EXPECT_FALSE(object.unlit);
    }
    expectVec(scene.objects[0].size, {20, 0, 20});
    EXPECT_FALSE(scene.objects[0].checker.has_value()); // no "checker": a plain plane
    expectVec(scene.objects[1].size, {1, 1, 1});
    EXPECT_FLOAT_EQ(scene.objects[2].radius, 0.5f);
    EXPECT_FALSE(scene.objects[2].orbit.has_value());

    const Object& plane = scene.objects[3];
    ASSERT_TRUE(plane.checker.has_value());
    expectVec(plane.checker->color, {0.2f, 0.2f, 0.2f});
    EXPECT_FLOAT_EQ(plane.checker->size, 1);
    ASSERT_TRUE(plane.orbit.has_value());
    expectVec(plane.orbit->center, {0, 0, 0});
    expectVec(plane.orbit->axis, {0, 1, 0});
    EXPECT_FLOAT_EQ(plane.orbit->periodS, 10);
}

TEST(SceneJson, NegativeOrbitPeriodTurnsClockwise) {
    const Scene scene = parseOk(R"({"objects": [
        {"type": "sphere", "center": [1, 0, 0], "orbit": {"period_s": 4}},
        {"type": "sphere", "center": [1, 0, 0], "orbit": {"period_s": -4}}]})");
    ASSERT_EQ(scene.objects.size(), 2u);
    // A quarter turn about +Y: counter-clockwise seen from above takes +X to -Z.
    const glm::vec3 forward = objectCenterAt(scene.objects[0], 1.0);
    const glm::vec3 backward = objectCenterAt(scene.objects[1], 1.0);
    EXPECT_NEAR(forward.z, -1.0f, 1e-5f);
    EXPECT_NEAR(backward.z, 1.0f, 1e-5f);
}

TEST(SceneJson, BracketsInsideStringsAreNotNesting) {
    // Escaped quotes must not end the string early and let the brackets count.
    const std::string name = std::string(100, '[') + "\\\"" + std::string(100, '{');
    const Scene scene = parseOk(R"({"ball": {"normal_map": ")" + name + R"("}})");
    EXPECT_EQ(scene.mirrors[0].normalMap, std::string(100, '[') + "\"" + std::string(100, '{'));
}

TEST(SceneJson, NestingOf64IsAllowed) {
    const Result<Scene> scene = parseScene(std::string(64, '[') + std::string(64, ']'), "scene.json");
    ASSERT_FALSE(scene.ok());
    // Past the depth check, to the top-level check.
    EXPECT_NE(scene.error().message.find("the top level must be an object"), std::string::npos)
        << scene.error().message;
}

TEST(SceneJson, PathologicalNestingFailsWithoutOverflowingTheStack) {
    const Result<Scene> scene = parseScene(std::string(100000, '['), "scene.json");
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().message, "scene.json:1:65: nesting deeper than 64");
}

TEST(SceneJson, TextOverTheSizeLimitIsRefused) {
    const std::string huge = "{" + std::string(kMaxSceneBytes, ' ') + "}";
    const Result<Scene> scene = parseScene(huge, "scene.json");
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().message, "scene.json: larger than 16 MiB, too big for a scene");
}

TEST(SceneJson, NormalMapResolvesAgainstTheSourceDirectory) {
    const std::string text = R"({"ball": {"normal_map": "maps/dimples.png"}})";
    EXPECT_EQ(parseOk(text, "scenes/demo.json").mirrors[0].normalMap, "scenes/maps/dimples.png");
    EXPECT_EQ(parseOk(text, "demo.json").mirrors[0].normalMap, "maps/dimples.png");
    EXPECT_EQ(parseOk(R"({"ball": {"normal_map": "/abs/n.png"}})", "scenes/demo.json").mirrors[0].normalMap,
              "/abs/n.png");
}

// ---- Files ----

// A fresh directory under the system temp dir, removed with everything in it.
struct ScratchDir {
    fs::path path;
    ScratchDir() {
        const auto* test = testing::UnitTest::GetInstance()->current_test_info();
        path = fs::temp_directory_path() / ("dimple_" + std::string(test->name()) + "_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDir() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name, std::ios::binary) << text;
        return (path / name).string();
    }
};

TEST(SceneFile, LoadsAndResolvesTheNormalMapBesideIt) {
    const ScratchDir dir;
    const std::string file =
        dir.write("scene.json", R"({"ball": {"normal_map": "n.png"}, "objects": [{"type": "box"}]})");
    const Result<Scene> scene = loadSceneFile(file);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    EXPECT_EQ(scene->mirrors[0].normalMap, (dir.path / "n.png").string());
    EXPECT_EQ(scene->objects.size(), 1u);
}

TEST(SceneFile, ErrorsNameTheFile) {
    const ScratchDir dir;
    const std::string file = dir.write("broken.json", "{\n  \"sky\": \n}");
    const Result<Scene> scene = loadSceneFile(file);
    ASSERT_FALSE(scene.ok());
    EXPECT_TRUE(scene.error().message.starts_with(file + ":3:1: syntax error")) << scene.error().message;
}

TEST(SceneFile, MissingFileSaysWhy) {
    const ScratchDir dir;
    const std::string file = (dir.path / "nowhere.json").string();
    const Result<Scene> scene = loadSceneFile(file);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().message, file + ": cannot read: No such file or directory");
}

TEST(SceneFile, DirectoryIsNotAScene) {
    const ScratchDir dir;
    const Result<Scene> scene = loadSceneFile(dir.path.string());
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().message, dir.path.string() + ": cannot read: it is a directory");
}

} // namespace
} // namespace dimple
