#include "scene/scene_json.h"

#include "core/read_file.h"
#include "scene/ball_json.h"
#include "scene/gltf_file.h"
#include "scene/gltf_world.h"
#include "scene/json_document.h"
#include "scene/json_read.h"
#include "scene/light_json.h"
#include "scene/mirror_mesh.h"

#include <filesystem>
#include <map>

namespace dimple {
namespace {

using namespace json_read;

Camera readCamera(const json& v) {
    const Fields f(v, "camera", {"position", "target", "fov_y_deg"});
    Camera camera;
    f.read("position", camera.position, anyValue);
    f.read("target", camera.target, anyValue);
    f.read("fov_y_deg", camera.fovYDeg, fovRange);
    if (camera.target == camera.position)
        fail(f.path("target"), "must differ from camera.position, got " + show(camera.target));
    return camera;
}

Sky readSky(const json& v) {
    const Fields f(v, "sky", {"top", "bottom"});
    Sky sky;
    f.read("top", sky.top, unitRange);
    f.read("bottom", sky.bottom, unitRange);
    return sky;
}

Checker readChecker(const json& v, const std::string& path) {
    const Fields f(v, path, {"color", "size"});
    Checker checker;
    f.read("color", checker.color, unitRange);
    f.read("size", checker.size, positive);
    return checker;
}

Orbit readOrbit(const json& v, const std::string& path) {
    const Fields f(v, path, {"center", "axis", "period_s"});
    Orbit orbit;
    f.read("center", orbit.center, anyValue);
    f.read("axis", orbit.axis, anyValue);
    requireNonZero(orbit.axis, f.path("axis"));
    // A negative period is allowed and turns the other way: clockwise seen from
    // the axis tip, since objectCenterAt's angle runs backwards with it.
    f.read("period_s", orbit.periodS, nonZero);
    return orbit;
}

// A gltf object's file as the scene names it, and where, for the errors of
// loading it once the whole scene has been read.
struct ModelRef {
    std::string path;
    std::string where;
};

// The file gives a model its look and its size: what the other shapes say in
// these keys it says itself, or "scale" says.
Object readModel(const json& v, const std::string& path, std::vector<ModelRef>& refs) {
    for (const char* key : {"color", "checker", "unlit", "size", "radius"})
        if (v.contains(key))
            fail(jsonChild(path, key),
                 R"(not for a gltf object: its materials and size come from its file (resize it with "scale"))");
    const Fields f(v, path, {"type", "path", "position", "rotation_deg", "scale", "orbit"}, " for a gltf");
    const json* file = f.find("path");
    if (!file) fail(path, R"(missing "path" (the glTF file, relative to the scene file's folder))");
    if (!file->is_string() || file->get_ref<const std::string&>().empty())
        fail(f.path("path"), "expected a file path, got " + describe(*file));
    Object object;
    object.shape = Shape::Model;
    f.read("position", object.center, anyValue);
    f.read("rotation_deg", object.rotationDeg, anyValue);
    if (const json* scale = f.find("scale")) object.scale = readScale(*scale, f.path("scale"));
    if (const json* orbit = f.find("orbit")) object.orbit = readOrbit(*orbit, f.path("orbit"));
    object.model = std::uint32_t(refs.size());
    refs.push_back({file->get<std::string>(), path});
    return object;
}

Object readObject(const json& v, const std::string& path, std::vector<ModelRef>& refs) {
    if (!v.is_object()) fail(path, "expected an object, got " + describe(v));
    const auto type = v.find("type");
    if (type == v.end()) fail(path, "missing \"type\" (plane, box, sphere or gltf)");
    Object object;
    if (*type == "plane") {
        object.shape = Shape::Plane;
        object.size = {20.0f, 0.0f, 20.0f};
    } else if (*type == "box") {
        object.shape = Shape::Box;
    } else if (*type == "sphere") {
        object.shape = Shape::Sphere;
    } else if (*type == "gltf") {
        return readModel(v, path, refs);
    } else {
        fail(jsonChild(path, "type"), "expected \"plane\", \"box\", \"sphere\" or \"gltf\", got " + describe(*type));
    }
    if (object.shape != Shape::Plane && v.contains("checker"))
        fail(jsonChild(path, "checker"), "only a plane can have one, not a " + type->get<std::string>());

    const std::string_view extent = object.shape == Shape::Sphere ? "radius" : "size";
    const Fields f(v, path, {"type", "center", extent, "color", "checker", "unlit", "orbit"},
                   " for a " + type->get<std::string>());
    f.read("center", object.center, anyValue);
    f.read("color", object.color, unitRange);
    f.read("unlit", object.unlit);
    if (object.shape == Shape::Sphere) {
        f.read("radius", object.radius, positive);
    } else if (object.shape == Shape::Box) {
        f.read("size", object.size, positive);
    } else if (const json* size = f.find("size")) {
        const glm::vec2 xz = readVector<2>(*size, f.path("size"), positive);
        object.size = {xz.x, 0.0f, xz.y};
    }
    if (const json* checker = f.find("checker")) object.checker = readChecker(*checker, f.path("checker"));
    if (const json* orbit = f.find("orbit")) object.orbit = readOrbit(*orbit, f.path("orbit"));
    return object;
}

Scene readScene(const json& root, std::vector<ModelRef>& refs) {
    if (!root.is_object()) fail("", "the top level must be an object, got " + describe(root));
    const Fields f(root, "", {"camera", "sky", "light", "lights", "ambient", "ball", "objects"});
    Scene scene;
    if (const json* v = f.find("camera")) scene.camera = readCamera(*v);
    if (const json* v = f.find("sky")) scene.sky = readSky(*v);
    readLights(f, scene);
    // `ball` is the one mirror's entry.
    if (const json* v = f.find("ball")) scene.mirrors[0] = readBall(*v);
    if (const json* v = f.find("objects")) {
        if (!v->is_array()) fail("objects", "expected an array, got " + describe(*v));
        for (std::size_t i = 0; i < v->size(); ++i)
            scene.objects.push_back(readObject((*v)[i], jsonElement("objects", i), refs));
    }
    return scene;
}

// Two objects naming one file, however they spell it, share one model: the
// paths are compared as the file system resolves them.
std::filesystem::path fileKey(const std::string& path) {
    std::error_code ec;
    std::filesystem::path key = std::filesystem::weakly_canonical(path, ec);
    return ec ? std::filesystem::path(path).lexically_normal() : key;
}

// Loads each file the objects name once, points the objects at them, and
// adds the files' lights where the objects place them at time 0.
Status loadModels(Scene& scene, const std::vector<ModelRef>& refs, const std::filesystem::path& folder,
                  const std::string& source) {
    std::map<std::filesystem::path, std::uint32_t> loaded;
    std::vector<std::uint32_t> modelOf(refs.size());
    for (std::size_t i = 0; i < refs.size(); ++i) {
        const std::string path = (folder / refs[i].path).string();
        const auto [known, fresh] = loaded.try_emplace(fileKey(path), std::uint32_t(scene.models.size()));
        if (fresh) {
            auto asset = loadGltf(path);
            if (!asset)
                return Error{
                    fmt::format("{}: {}: {}", source, jsonChild(refs[i].where, "path"), asset.error().message)};
            scene.models.push_back({path, std::make_shared<const GltfAsset>(std::move(asset).value())});
        }
        modelOf[i] = known->second;
    }
    for (Object& object : scene.objects) {
        if (object.shape != Shape::Model) continue;
        object.model = modelOf[object.model];
        for (const GltfLight& light : scene.models[object.model].asset->lights)
            scene.lights.push_back(sceneLight(light, objectPlacement(object, 0.0)));
    }
    return Ok{};
}

} // namespace

std::optional<ReflectionMode> reflectionModeNamed(std::string_view name) {
    if (name == "centre" || name == "center") return ReflectionMode::Centre;
    if (name == "corrected") return ReflectionMode::Corrected;
    return std::nullopt;
}

const char* reflectionModeName(ReflectionMode mode) {
    return mode == ReflectionMode::Corrected ? "corrected" : "centre";
}

Result<Scene> parseScene(std::string_view text, const std::string& source) {
    if (text.size() > kMaxSceneBytes)
        return Error{fmt::format("{}: larger than {} MiB, too big for a scene", source, kMaxSceneBytes >> 20)};
    const Result<json> document = readJsonDocument(text, source, kMaxSceneNesting);
    if (!document) return document.error();
    Scene scene;
    std::vector<ModelRef> refs;
    try {
        scene = readScene(*document, refs);
    } catch (const Invalid& invalid) {
        return Error{fmt::format("{}: {}", source, invalid.message)};
    }
    // parent_path() of a bare name is empty, and joining an absolute path
    // replaces the base: both keep the path as written.
    const std::filesystem::path folder = std::filesystem::path(source).parent_path();
    for (MirrorDesc& mirror : scene.mirrors) {
        if (!mirror.normalMap.empty()) mirror.normalMap = (folder / mirror.normalMap).string();
        if (!mirror.meshSource) continue;
        mirror.meshSource->path = (folder / mirror.meshSource->path).string();
        if (auto body = loadMirrorBody(mirror); !body)
            return Error{fmt::format("{}: ball.mesh: {}", source, body.error().message)};
    }
    if (auto loaded = loadModels(scene, refs, folder, source); !loaded) return loaded.error();
    return scene;
}

Result<Scene> loadSceneFile(const std::string& path) {
    const auto bytes = readWholeFile(path, kMaxSceneBytes);
    if (!bytes) return bytes.error();
    return parseScene(std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()), path);
}

} // namespace dimple
