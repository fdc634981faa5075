#pragma once
// Objects for test scenes, in one line each.

#include "scene/scene.h"

namespace dimple::test {

inline Object unlitBox(glm::vec3 center, glm::vec3 size, glm::vec3 color) {
    Object o;
    o.shape = Shape::Box;
    o.center = center;
    o.size = size;
    o.color = color;
    o.unlit = true;
    return o;
}

inline Object unlitSphere(glm::vec3 center, float radius, glm::vec3 color) {
    Object o;
    o.shape = Shape::Sphere;
    o.center = center;
    o.radius = radius;
    o.color = color;
    o.unlit = true;
    return o;
}

// A glTF model (scene.models[model]) placed as objectPlacement places it.
inline Object modelObject(std::uint32_t model, glm::vec3 center = glm::vec3(0.0f),
                          glm::vec3 rotationDeg = glm::vec3(0.0f), glm::vec3 scale = glm::vec3(1.0f)) {
    Object o;
    o.shape = Shape::Model;
    o.model = model;
    o.center = center;
    o.rotationDeg = rotationDeg;
    o.scale = scale;
    return o;
}

// The demo scene with nothing orbiting: every frame of it is the same.
inline Scene stillDemoScene() {
    Scene scene = demoScene();
    for (Object& o : scene.objects) o.orbit.reset();
    return scene;
}

} // namespace dimple::test
