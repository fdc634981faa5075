#include "scene/scene.h"

#include "scene/gltf_asset.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace dimple {

namespace {
glm::mat4 turn(glm::vec3 rotationDeg) {
    const glm::vec3 r = glm::radians(rotationDeg);
    return glm::rotate(glm::mat4(1.0f), r.z, glm::vec3(0, 0, 1)) *
           glm::rotate(glm::mat4(1.0f), r.y, glm::vec3(0, 1, 0)) *
           glm::rotate(glm::mat4(1.0f), r.x, glm::vec3(1, 0, 0));
}
} // namespace

glm::mat4 mirrorModel(const MirrorDesc& mirror) {
    if (mirror.meshSource)
        return glm::translate(glm::mat4(1.0f), mirror.meshSource->position) * turn(mirror.meshSource->rotationDeg);
    return glm::scale(glm::translate(glm::mat4(1.0f), mirror.center), glm::vec3(mirror.radius));
}

float mirrorMetresPerUnit(const MirrorDesc& mirror) { return mirror.meshSource ? 1.0f : mirror.radius; }

glm::vec3 objectCenterAt(const Object& object, double timeS) {
    if (!object.orbit) return object.center;
    const Orbit& orbit = *object.orbit;
    // fmod first: at large t a float angle would lose the fraction of a turn.
    const double turns = std::fmod(timeS / static_cast<double>(orbit.periodS), 1.0);
    const float angle = static_cast<float>(turns) * glm::two_pi<float>();
    // A positive angle about the axis is counter-clockwise seen from its tip.
    const glm::quat spin = glm::angleAxis(angle, glm::normalize(orbit.axis));
    return orbit.center + spin * (object.center - orbit.center);
}

glm::mat4 objectPlacement(const Object& object, double timeS) {
    return glm::translate(glm::mat4(1.0f), objectCenterAt(object, timeS)) * turn(object.rotationDeg) *
           glm::scale(glm::mat4(1.0f), object.scale);
}

float boundingRadius(const Object& object, const std::vector<SceneModel>& models) {
    switch (object.shape) {
    case Shape::Plane: return 0.5f * std::hypot(object.size.x, object.size.z);
    case Shape::Box: return 0.5f * glm::length(object.size);
    case Shape::Sphere: return object.radius;
    case Shape::Model: {
        if (object.model >= models.size() || !models[object.model].asset) return 0.0f;
        const GltfAsset& asset = *models[object.model].asset;
        // The farthest corner of the asset's box from the object's origin,
        // scaled by the largest axis scale: rotation cannot take it farther.
        const glm::vec3 far = glm::max(glm::abs(asset.boundsMin), glm::abs(asset.boundsMax));
        const glm::vec3 s = glm::abs(object.scale);
        return glm::length(far) * std::max({s.x, s.y, s.z});
    }
    }
    return 0.0f;
}

Scene demoScene() {
    Scene scene;
    auto add = [&scene](Shape shape, glm::vec3 center, glm::vec3 size, float radius, glm::vec3 color) -> Object& {
        Object o;
        o.shape = shape;
        o.center = center;
        o.size = size;
        o.radius = radius;
        o.color = color;
        scene.objects.push_back(o);
        return scene.objects.back();
    };
    Object& floor = add(Shape::Plane, {0, 0, 0}, {24, 0, 24}, 0, {0.82f, 0.82f, 0.8f});
    floor.checker = Checker{{0.22f, 0.22f, 0.25f}, 1.0f};
    // Close to the surface (within one radius), so the centre approximation visibly fails.
    add(Shape::Box, {1.9f, 0.45f, 0.6f}, {0.9f, 0.9f, 0.9f}, 0, {0.9f, 0.2f, 0.2f});
    add(Shape::Sphere, {-1.7f, 0.5f, 0.9f}, {}, 0.5f, {0.2f, 0.75f, 0.3f});
    add(Shape::Box, {0.2f, 0.3f, -1.8f}, {0.6f, 0.6f, 0.6f}, 0, {0.95f, 0.8f, 0.15f});
    // Farther out, all around, so every cube face has something to show.
    add(Shape::Box, {4.5f, 1.0f, -3.0f}, {1.2f, 2.0f, 1.2f}, 0, {0.25f, 0.35f, 0.9f});
    add(Shape::Sphere, {-4.0f, 1.2f, -3.5f}, {}, 1.2f, {0.85f, 0.4f, 0.85f});
    add(Shape::Box, {-5.0f, 0.75f, 3.0f}, {1.5f, 1.5f, 1.5f}, 0, {0.95f, 0.55f, 0.15f});
    // Behind the default camera, so the mirror shows what the viewer cannot.
    add(Shape::Box, {0.0f, 1.5f, 9.0f}, {2.0f, 3.0f, 0.5f}, 0, {0.15f, 0.75f, 0.8f}).unlit = true;
    add(Shape::Sphere, {2.2f, 3.2f, -1.5f}, {}, 0.4f, {1.0f, 1.0f, 1.0f}).unlit = true;
    // Two orbiting objects, one of them grazing the ball.
    Object& moon = add(Shape::Sphere, {-1.24f, 1.0f, -1.24f}, {}, 0.3f, {0.95f, 0.95f, 0.3f});
    moon.orbit = Orbit{{0.0f, 1.0f, 0.0f}, {0.2f, 1.0f, 0.0f}, 8.0f};
    Object& cube = add(Shape::Box, {3.0f, 0.4f, 0.0f}, {0.5f, 0.5f, 0.5f}, 0, {0.3f, 0.9f, 0.9f});
    cube.orbit = Orbit{{0.0f, 0.4f, 0.0f}, {0.0f, 1.0f, 0.0f}, 14.0f};
    return scene;
}

} // namespace dimple
