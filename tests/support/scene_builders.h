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

// The demo scene with nothing orbiting: every frame of it is the same.
inline Scene stillDemoScene() {
    Scene scene = demoScene();
    for (Object& o : scene.objects) o.orbit.reset();
    return scene;
}

} // namespace dimple::test
