// The scene file's `lights`, `light` and `ambient`: what each kind of light
// must, may and must not say, and the one-line message for each mistake.

#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dimple {
namespace {

struct BadLights {
    std::string name;
    std::string text;
    std::string expected; // the whole message after "scene.json: "
};

// A `lights` list holding one entry.
std::string oneLight(const std::string& fields) { return R"({"lights": [{)" + fields + "}]}"; }

const std::string kSpot = R"("type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0])";

std::vector<BadLights> badLights() {
    return {
        // The list and its entries.
        {"ListIsAnObject", R"({"lights": {}})", "lights: expected an array, got an object"},
        {"EntryIsANumber", R"({"lights": [1]})", "lights[0]: expected an object, got 1"},
        {"EntryWithoutType", oneLight(R"("position": [0, 1, 0])"),
         R"(lights[0]: missing "type" (directional, point or spot))"},
        {"UnknownType", oneLight(R"("type": "area")"),
         R"(lights[0].type: expected "directional", "point" or "spot", got "area")"},
        {"TypeNotAString", oneLight(R"("type": 2)"),
         R"(lights[0].type: expected "directional", "point" or "spot", got 2)"},
        {"ErrorNamesItsEntry",
         R"({"lights": [{"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 2, 0]},
            {"type": "point", "position": [0, 3, 0], "range": 0}]})",
         "lights[2].range: must be > 0, got 0"},
        {"MisspeltKey", oneLight(R"("type": "point", "position": [0, 1, 0], "intensty": 2)"),
         R"(lights[0]: unknown key "intensty" for a point light (did you mean "intensity"?))"},

        // What each kind needs.
        {"DirectionalWithoutDirection", oneLight(R"("type": "directional")"),
         R"(lights[0]: missing "direction" for a directional light)"},
        {"PointWithoutPosition", oneLight(R"("type": "point")"), R"(lights[0]: missing "position" for a point light)"},
        {"SpotWithoutPosition", oneLight(R"("type": "spot", "direction": [0, -1, 0])"),
         R"(lights[0]: missing "position" for a spot light)"},
        {"SpotWithoutDirection", oneLight(R"("type": "spot", "position": [0, 1, 0])"),
         R"(lights[0]: missing "direction" for a spot light)"},

        // What each kind must not say.
        {"PositionOnADirectional", oneLight(R"("type": "directional", "direction": [0, -1, 0], "position": [0, 1, 0])"),
         R"(lights[0]: unknown key "position" for a directional light)"},
        {"RangeOnADirectional", oneLight(R"("type": "directional", "direction": [0, -1, 0], "range": 5)"),
         R"(lights[0]: unknown key "range" for a directional light)"},
        {"DirectionOnAPoint", oneLight(R"("type": "point", "position": [0, 1, 0], "direction": [0, -1, 0])"),
         R"(lights[0]: unknown key "direction" for a point light)"},
        {"ConeOnAPoint", oneLight(R"("type": "point", "position": [0, 1, 0], "outer_cone_deg": 30)"),
         R"(lights[0]: unknown key "outer_cone_deg" for a point light)"},
        {"AmbientInAnEntry", oneLight(R"("type": "point", "position": [0, 1, 0], "ambient": 0.1)"),
         R"(lights[0]: unknown key "ambient" for a point light)"},

        // Values.
        {"ZeroDirection", oneLight(R"("type": "directional", "direction": [0, 0, 0])"),
         "lights[0].direction: must not be zero, got [0, 0, 0]"},
        {"ZeroSpotDirection", oneLight(R"("type": "spot", "position": [0, 1, 0], "direction": [0, 0, 0])"),
         "lights[0].direction: must not be zero, got [0, 0, 0]"},
        {"ColourAboveOne", oneLight(R"("type": "point", "position": [0, 1, 0], "color": [1, 2, 1])"),
         "lights[0].color[1]: must be in [0, 1], got 2"},
        {"NegativeIntensity", oneLight(R"("type": "point", "position": [0, 1, 0], "intensity": -1)"),
         "lights[0].intensity: must be >= 0, got -1"},
        {"NegativeRange", oneLight(R"("type": "point", "position": [0, 1, 0], "range": -2)"),
         "lights[0].range: must be > 0, got -2"},
        {"PositionNotAVector", oneLight(R"("type": "point", "position": 1)"),
         "lights[0].position: expected an array of 3 numbers, got 1"},
        {"InnerAtOuter", oneLight(kSpot + R"(, "inner_cone_deg": 30, "outer_cone_deg": 30)"),
         "lights[0].inner_cone_deg: must be less than outer_cone_deg (30), got 30"},
        {"InnerPastTheDefaultOuter", oneLight(kSpot + R"(, "inner_cone_deg": 50)"),
         "lights[0].inner_cone_deg: must be less than outer_cone_deg (45), got 50"},
        {"OuterPastARightAngle", oneLight(kSpot + R"(, "outer_cone_deg": 95)"),
         "lights[0].outer_cone_deg: must be in [0, 90], got 95"},
        {"NegativeInner", oneLight(kSpot + R"(, "inner_cone_deg": -5)"),
         "lights[0].inner_cone_deg: must be in [0, 90], got -5"},

        // The shorthand and the ambient term.
        {"LightBesideLights", R"({"light": {}, "lights": []})",
         R"(light: not allowed beside "lights": it is the shorthand for one directional light, so add that to "lights")"},
        {"AmbientTwice", R"({"light": {"ambient": 0.2}, "ambient": 0.3})",
         R"(ambient: given twice, here and as "light.ambient": keep one)"},
        {"AmbientAboveOne", R"({"ambient": 1.5})", "ambient: must be in [0, 1], got 1.5"},
        {"AmbientNotANumber", R"({"ambient": "dim"})", R"(ambient: expected a number, got "dim")"},
    };
}

class SceneLightsBadInput : public testing::TestWithParam<BadLights> {};

TEST_P(SceneLightsBadInput, SaysWhereAndWhatInOneLine) {
    const Result<Scene> scene = parseScene(GetParam().text, "scene.json");
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().message, "scene.json: " + GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(Table, SceneLightsBadInput, testing::ValuesIn(badLights()),
                         [](const testing::TestParamInfo<BadLights>& info) { return info.param.name; });

Scene parseOk(const std::string& text) {
    Result<Scene> scene = parseScene(text, "scene.json");
    EXPECT_TRUE(scene.ok()) << scene.error().message;
    return scene.ok() ? std::move(scene).value() : Scene{};
}

void expectVec(glm::vec3 actual, glm::vec3 expected) {
    EXPECT_FLOAT_EQ(actual.x, expected.x);
    EXPECT_FLOAT_EQ(actual.y, expected.y);
    EXPECT_FLOAT_EQ(actual.z, expected.z);
}

TEST(SceneLights, EveryKindGivesTheValuesWritten) {
    const Scene scene = parseOk(R"({
      "ambient": 0.1,
      "lights": [
        { "type": "directional", "direction": [1, -2, 0], "color": [1, 0.5, 0.25], "intensity": 0.5 },
        { "type": "point", "position": [1, 2, 3], "color": [0.2, 0.4, 0.6], "intensity": 4, "range": 10 },
        { "type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0.5], "intensity": 8, "range": 12,
          "inner_cone_deg": 10, "outer_cone_deg": 25 }
      ]
    })");
    EXPECT_FLOAT_EQ(scene.ambient, 0.1f);
    ASSERT_EQ(scene.lights.size(), 3u);
    const Light& sun = scene.lights[0];
    EXPECT_EQ(sun.type, LightType::Directional);
    expectVec(sun.direction, {1, -2, 0});
    expectVec(sun.color, {1, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(sun.intensity, 0.5f);

    const Light& bulb = scene.lights[1];
    EXPECT_EQ(bulb.type, LightType::Point);
    expectVec(bulb.position, {1, 2, 3});
    expectVec(bulb.color, {0.2f, 0.4f, 0.6f});
    EXPECT_FLOAT_EQ(bulb.intensity, 4);
    EXPECT_FLOAT_EQ(bulb.range, 10);

    const Light& spot = scene.lights[2];
    EXPECT_EQ(spot.type, LightType::Spot);
    expectVec(spot.position, {0, 5, 0});
    expectVec(spot.direction, {0, -1, 0.5f});
    EXPECT_FLOAT_EQ(spot.intensity, 8);
    EXPECT_FLOAT_EQ(spot.range, 12);
    EXPECT_FLOAT_EQ(spot.innerConeDeg, 10);
    EXPECT_FLOAT_EQ(spot.outerConeDeg, 25);
}

// The README's defaults, written out: a changed initialiser would agree with itself.
TEST(SceneLights, LeftOutKeysTakeTheDocumentedDefaults) {
    const Scene scene = parseOk(R"({"lights": [{"type": "point", "position": [0, 1, 0]}, )"
                                "{" +
                                kSpot + "}]}");
    ASSERT_EQ(scene.lights.size(), 2u);
    for (const Light& light : scene.lights) {
        expectVec(light.color, {1, 1, 1});
        EXPECT_FLOAT_EQ(light.intensity, 1);
        EXPECT_FLOAT_EQ(light.range, 0); // no range window
    }
    EXPECT_FLOAT_EQ(scene.lights[1].innerConeDeg, 0);
    EXPECT_FLOAT_EQ(scene.lights[1].outerConeDeg, 45);
    EXPECT_FLOAT_EQ(scene.ambient, 0.25f);
}

TEST(SceneLights, AnEmptyListLeavesOnlyTheAmbientTerm) {
    const Scene scene = parseOk(R"({"lights": [], "ambient": 0.5})");
    EXPECT_TRUE(scene.lights.empty());
    EXPECT_FLOAT_EQ(scene.ambient, 0.5f);
}

// `light` stays the shorthand for a one-entry `lights`, and its ambient
// means what the top-level key does.
TEST(SceneLights, TheShorthandIsOneDirectionalLight) {
    const Scene shorthand = parseOk(R"({"light": {"direction": [0, -1, 1], "color": [1, 0.9, 0.8], "ambient": 0.3}})");
    const Scene list = parseOk(R"({"ambient": 0.3,
        "lights": [{"type": "directional", "direction": [0, -1, 1], "color": [1, 0.9, 0.8]}]})");
    for (const Scene* scene : {&shorthand, &list}) {
        ASSERT_EQ(scene->lights.size(), 1u);
        EXPECT_EQ(scene->lights[0].type, LightType::Directional);
        expectVec(scene->lights[0].direction, {0, -1, 1});
        expectVec(scene->lights[0].color, {1, 0.9f, 0.8f});
        EXPECT_FLOAT_EQ(scene->lights[0].intensity, 1);
        EXPECT_FLOAT_EQ(scene->ambient, 0.3f);
    }
}

TEST(SceneLights, TopLevelAmbientGoesWithTheShorthandToo) {
    const Scene scene = parseOk(R"({"light": {"color": [1, 1, 0]}, "ambient": 0.05})");
    ASSERT_EQ(scene.lights.size(), 1u);
    expectVec(scene.lights[0].color, {1, 1, 0});
    EXPECT_FLOAT_EQ(scene.ambient, 0.05f);
}

} // namespace
} // namespace dimple
