#include "scene/light_json.h"

#include <optional>

namespace dimple {
namespace {

using namespace json_read;

// KHR_lights_punctual's limit: past 90 degrees off its axis a spot would
// light more than a hemisphere.
constexpr NumberRule coneRange = [](float x) -> const char* {
    return x >= 0 && x <= 90 ? nullptr : "must be in [0, 90]";
};

// `light`: the one directional light (its `ambient` is the caller's).
Light readShorthand(const Fields& f) {
    Light light;
    f.read("direction", light.direction, anyValue);
    requireNonZero(light.direction, f.path("direction"));
    f.read("color", light.color, unitRange);
    return light;
}

std::optional<LightType> lightTypeNamed(const json& type) {
    if (type == "directional") return LightType::Directional;
    if (type == "point") return LightType::Point;
    if (type == "spot") return LightType::Spot;
    return std::nullopt;
}

// Each kind's keys: anything else, a point light's direction or a
// directional light's range, is an unknown key for that kind.
Fields entryFields(const json& v, const std::string& path, LightType type, const std::string& owner) {
    switch (type) {
    case LightType::Directional: return Fields(v, path, {"type", "direction", "color", "intensity"}, owner);
    case LightType::Point: return Fields(v, path, {"type", "position", "color", "intensity", "range"}, owner);
    case LightType::Spot: break;
    }
    return Fields(v, path,
                  {"type", "direction", "position", "color", "intensity", "range", "inner_cone_deg", "outer_cone_deg"},
                  owner);
}

void require(const Fields& f, const std::string& path, std::string_view key, const std::string& owner) {
    if (!f.find(key)) fail(path, fmt::format("missing {}{}", json(std::string(key)).dump(), owner));
}

Light readEntry(const json& v, const std::string& path) {
    if (!v.is_object()) fail(path, "expected an object, got " + describe(v));
    const auto type = v.find("type");
    if (type == v.end()) fail(path, R"(missing "type" (directional, point or spot))");
    const std::optional<LightType> named = lightTypeNamed(*type);
    if (!named) fail(jsonChild(path, "type"), R"(expected "directional", "point" or "spot", got )" + describe(*type));
    Light light;
    light.type = *named;
    const std::string owner = " for a " + type->get<std::string>() + " light";
    const Fields f = entryFields(v, path, light.type, owner);
    if (light.type != LightType::Point) {
        require(f, path, "direction", owner);
        f.read("direction", light.direction, anyValue);
        requireNonZero(light.direction, f.path("direction"));
    }
    if (light.type != LightType::Directional) {
        require(f, path, "position", owner);
        f.read("position", light.position, anyValue);
        f.read("range", light.range, positive);
    }
    f.read("color", light.color, unitRange);
    f.read("intensity", light.intensity, nonNegative);
    if (light.type == LightType::Spot) {
        f.read("inner_cone_deg", light.innerConeDeg, coneRange);
        f.read("outer_cone_deg", light.outerConeDeg, coneRange);
        // The smooth edge runs from the inner cone out to the outer one.
        if (!(light.innerConeDeg < light.outerConeDeg))
            fail(f.path("inner_cone_deg"),
                 fmt::format("must be less than outer_cone_deg ({}), got {}", light.outerConeDeg, light.innerConeDeg));
    }
    return light;
}

} // namespace

void readLights(const Fields& top, Scene& scene) {
    const json* list = top.find("lights");
    if (const json* shorthand = top.find("light")) {
        if (list)
            fail("light", R"(not allowed beside "lights": it is the shorthand for one directional light, )"
                          R"(so add that to "lights")");
        const Fields f(*shorthand, "light", {"direction", "color", "ambient"});
        scene.lights = {readShorthand(f)};
        if (f.find("ambient") && top.find("ambient"))
            fail("ambient", R"(given twice, here and as "light.ambient": keep one)");
        f.read("ambient", scene.ambient, unitRange);
    }
    if (list) {
        if (!list->is_array()) fail("lights", "expected an array, got " + describe(*list));
        scene.lights.clear();
        for (std::size_t i = 0; i < list->size(); ++i)
            scene.lights.push_back(readEntry((*list)[i], jsonElement("lights", i)));
    }
    top.read("ambient", scene.ambient, unitRange);
}

} // namespace dimple
