#include "scene/ball_json.h"

#include "scene/scene_json.h"

namespace dimple {
namespace {

using namespace json_read;

// A size in texels: whole numbers, at least the 4x2 any map must be.
glm::ivec2 readMapSize(const json& v, const std::string& path) {
    const glm::vec2 size = readVector<2>(v, path, positive);
    if (size != glm::floor(size) || size.x < 4.0f || size.y < 2.0f || size.x > 65536.0f || size.y > 65536.0f)
        fail(path, "expected [width, height] in whole texels, at least [4, 2], got " + describe(v));
    return glm::ivec2(size);
}

MirrorMeshSource readMesh(const json& v, const std::string& path) {
    if (!v.is_object()) fail(path, R"(expected {"path": "FILE.glb", "node": "NAME"}, got )" + describe(v));
    const Fields f(v, path, {"path", "node"});
    MirrorMeshSource mesh;
    const json* file = f.find("path");
    if (!file) fail(path, R"(missing "path" (the glTF file, relative to the scene file's folder))");
    if (!file->is_string() || file->get_ref<const std::string&>().empty())
        fail(f.path("path"), "expected a file path, got " + describe(*file));
    mesh.path = file->get<std::string>();
    if (const json* node = f.find("node")) {
        if (!node->is_string() || node->get_ref<const std::string&>().empty())
            fail(f.path("node"), "expected a node's name, got " + describe(*node));
        mesh.node = node->get<std::string>();
    }
    return mesh;
}

// The keys that place a mesh, which a sphere's center and radius replace.
void readPlacement(const Fields& f, const json& v, MirrorMeshSource& mesh) {
    for (const char* key : {"center", "radius"})
        if (v.contains(key))
            fail(f.path(key), R"(not for a mesh mirror: place it with "position" and size it with "scale")");
    f.read("position", mesh.position, anyValue);
    f.read("rotation_deg", mesh.rotationDeg, anyValue);
    if (const json* scale = f.find("scale")) mesh.scale = readScale(*scale, f.path("scale"));
    if (const json* centre = f.find("capture_center"))
        mesh.captureCenter = readVector<3>(*centre, f.path("capture_center"), anyValue);
}

} // namespace

MirrorDesc readBall(const json& v) {
    const Fields f(v, "ball",
                   {"center", "radius", "reflectance", "normal_map", "tint", "reflections", "mesh", "position",
                    "rotation_deg", "scale", "capture_center", "normal_map_size"});
    MirrorDesc ball;
    if (const json* mesh = f.find("mesh")) {
        ball.meshSource = readMesh(*mesh, f.path("mesh"));
        readPlacement(f, v, *ball.meshSource);
    } else {
        for (const char* key : {"position", "rotation_deg", "scale", "capture_center"})
            if (v.contains(key))
                fail(f.path(key), R"(only for a mesh mirror ("mesh"); a sphere has "center" and "radius")");
        f.read("center", ball.center, anyValue);
        f.read("radius", ball.radius, positive);
    }
    f.read("reflectance", ball.reflectance, unitRange);
    f.read("tint", ball.tint, nonNegative);
    if (const json* map = f.find("normal_map")) {
        // Empty already means "the shipped flat map"; saying so is leaving the key out.
        if (!map->is_string() || map->get_ref<const std::string&>().empty())
            fail(f.path("normal_map"), "expected a file path, got " + describe(*map));
        ball.normalMap = map->get<std::string>();
    }
    if (const json* size = f.find("normal_map_size"))
        ball.normalMapSize = readMapSize(*size, f.path("normal_map_size"));
    if (const json* mode = f.find("reflections")) {
        const auto named = mode->is_string() ? reflectionModeNamed(mode->get_ref<const std::string&>()) : std::nullopt;
        if (!named)
            fail(f.path("reflections"), R"(expected "centre" (or "center") or "corrected", got )" + describe(*mode));
        ball.reflections = *named;
    }
    return ball;
}

} // namespace dimple
