#include "scene/gltf_world.h"

#include "core/color.h"
#include "scene/gltf_file.h"
#include "scene/model_view.h"

#include <fmt/format.h>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cctype>
#include <memory>

namespace dimple {

bool isGltfPath(std::string_view path) {
    const auto endsWith = [path](std::string_view suffix) {
        return path.size() >= suffix.size() &&
               std::equal(suffix.begin(), suffix.end(), path.end() - std::ptrdiff_t(suffix.size()),
                          [](char s, char p) { return s == std::tolower(static_cast<unsigned char>(p)); });
    };
    return endsWith(".glb") || endsWith(".gltf");
}

Light sceneLight(const GltfLight& light, const glm::mat4& placement) {
    Light out;
    out.type = light.type == GltfLightType::Directional ? LightType::Directional
               : light.type == GltfLightType::Point     ? LightType::Point
                                                        : LightType::Spot;
    out.color = linearToSrgb(light.color);
    out.intensity = light.intensity / glm::pi<float>();
    out.position = glm::vec3(placement * glm::vec4(light.position, 1.0f));
    out.direction = glm::normalize(glm::mat3(placement) * light.direction);
    const glm::mat3 axes(placement);
    out.range = light.range * std::max({glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2])});
    out.innerConeDeg = glm::degrees(light.innerConeAngle);
    out.outerConeDeg = glm::degrees(light.outerConeAngle);
    return out;
}

Result<Scene> loadGltfWorld(const std::string& path, int cameraIndex) {
    auto loaded = loadGltf(path);
    if (!loaded) return loaded.error();
    const auto asset = std::make_shared<const GltfAsset>(std::move(loaded).value());
    const std::size_t cameras = asset->cameras.size();
    if (cameraIndex >= 0 && std::size_t(cameraIndex) >= cameras)
        return Error{fmt::format("--camera-index {}: {} has {}", cameraIndex, path,
                                 cameras == 0 ? std::string("no perspective cameras")
                                 : cameras == 1
                                     ? std::string("one perspective camera, 0")
                                     : fmt::format("{} perspective cameras, 0 to {}", cameras, cameras - 1))};

    Scene scene = demoScene();
    scene.objects.clear();
    scene.models.push_back({path, asset});
    Object model;
    model.shape = Shape::Model;
    scene.objects.push_back(model);
    if (!asset->lights.empty()) {
        scene.lights.clear();
        for (const GltfLight& light : asset->lights) scene.lights.push_back(sceneLight(light, glm::mat4(1.0f)));
    }

    const bool own = cameras > 0;
    scene.camera = own ? cameraFrom(asset->cameras[std::size_t(std::max(cameraIndex, 0))]) : framedCamera(*asset);
    const MirrorDesc ball = placeBall(*asset, scene.camera);
    scene.mirrors[0].center = ball.center;
    scene.mirrors[0].radius = ball.radius;
    if (own) {
        // The target only says which way the camera looks; at the ball's
        // depth, an orbit (bench --orbit) circles the part of the view it shows.
        const glm::vec3 forward = glm::normalize(scene.camera.target - scene.camera.position);
        scene.camera.target = scene.camera.position + forward * glm::dot(ball.center - scene.camera.position, forward);
    }
    return scene;
}

} // namespace dimple
