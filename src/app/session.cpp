#include "app/session.h"

#include "scene/gltf_world.h"
#include "scene/mirror_mesh.h"
#include "scene/scene_json.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace dimple::app {

MirrorMeshSource mirrorMeshArgument(const std::string& value) {
    MirrorMeshSource source;
    source.path = value;
    const std::size_t colon = value.rfind(':');
    if (!isGltfPath(value) && colon != std::string::npos) {
        source.path = value.substr(0, colon);
        source.node = value.substr(colon + 1);
    }
    return source;
}

namespace {

// --mirror-mesh: the scene's ball keeps its look (tint, reflectance,
// reflections), but not its map, which was painted for the sphere's UVs.
Status replaceBall(MirrorDesc& ball, const std::string& argument) {
    ball.meshSource = mirrorMeshArgument(argument);
    ball.normalMap.clear();
    ball.normalMapSize.reset();
    if (auto body = loadMirrorBody(ball); !body) return Error{"--mirror-mesh: " + body.error().message};
    return Ok{};
}

Result<NormalMapImage> builtInMap(const MirrorDesc& ball, int maxTextureSize) {
    if (ball.mesh && ball.mesh->normalTexture) {
        const NormalMapImage& map = *ball.mesh->normalTexture;
        if (std::max(map.width, map.height) > maxTextureSize)
            return Error{fmt::format("{}: its normalTexture is {}x{}, larger than this GPU's {} a side",
                                     ball.meshSource->path, map.width, map.height, maxTextureSize)};
        return map;
    }
    const glm::ivec2 size = ball.normalMapSize.value_or(
        glm::ivec2(kDefaultNormalMapWidth, ball.mesh ? kDefaultNormalMapWidth : kDefaultNormalMapWidth / 2));
    if (std::max(size.x, size.y) > maxTextureSize)
        return Error{fmt::format("ball.normal_map_size [{}, {}]: larger than this GPU's {} a side", size.x, size.y,
                                 maxTextureSize)};
    return flatNormalMap(size.x, size.y);
}

} // namespace

Result<Session> loadSession(const SceneOptions& options, int maxTextureSize) {
    Session session;
    const bool gltf = isGltfPath(options.scenePath);
    if (options.cameraIndex >= 0 && !gltf)
        return Error{"--camera-index picks one of a glTF file's cameras: --scene must name a .glb or .gltf"};
    if (options.scenePath.empty()) {
        session.scene = demoScene();
    } else {
        auto scene = gltf ? loadGltfWorld(options.scenePath, options.cameraIndex) : loadSceneFile(options.scenePath);
        if (!scene) return scene.error();
        session.scene = std::move(scene).value();
    }
    Scene& scene = session.scene;
    if (!options.mirrorMesh.empty())
        if (auto replaced = replaceBall(scene.mirrors[0], options.mirrorMesh); !replaced) return replaced.error();
    if (options.reflections) scene.mirrors[0].reflections = *options.reflections;
    if (options.cameraPosition) scene.camera.position = *options.cameraPosition;
    if (options.cameraTarget) scene.camera.target = *options.cameraTarget;
    if (scene.camera.position == scene.camera.target)
        return Error{fmt::format("camera target equals its position ({}, {}, {}): there is no view direction",
                                 scene.camera.position.x, scene.camera.position.y, scene.camera.position.z)};

    session.normalMapPath = options.normalMapPath.empty() ? scene.mirrors[0].normalMap : options.normalMapPath;
    if (session.normalMapPath.empty()) {
        auto map = builtInMap(scene.mirrors[0], maxTextureSize);
        if (!map) return map.error();
        session.normalMap = std::move(map).value();
    } else {
        auto map = loadNormalMap(session.normalMapPath, maxTextureSize);
        if (!map) return map.error();
        session.normalMap = std::move(map).value();
    }
    return session;
}

std::vector<std::string> sessionWarnings(const Session& session) {
    std::vector<std::string> warnings = modelWarnings(session.scene);
    if (!session.normalMap.warning.empty()) warnings.insert(warnings.begin(), session.normalMap.warning);
    return warnings;
}

std::vector<std::string> modelWarnings(const Scene& scene) {
    std::vector<std::string> warnings;
    for (const SceneModel& model : scene.models)
        for (const std::string& warning : model.asset->warnings) warnings.push_back(model.path + ": " + warning);
    for (const MirrorDesc& mirror : scene.mirrors)
        if (mirror.mesh)
            for (const std::string& warning : mirror.mesh->warnings)
                warnings.push_back(mirror.meshSource->path + ": " + warning);
    return warnings;
}

render::CameraPose initialCamera(const Scene& scene) {
    return {scene.camera.position, scene.camera.target - scene.camera.position, scene.camera.fovYDeg};
}

render::CameraPose orbited(const render::CameraPose& start, glm::vec3 target, float degrees) {
    const glm::mat3 turn = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0)));
    return {target + turn * (start.position - target), turn * start.forward, start.fovYDeg};
}

} // namespace dimple::app
