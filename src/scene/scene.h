#pragma once
// The scene description: what a scene file says, in the file's own units.
// Right-handed, +Y up, metres, colours sRGB in 0..1. The renderer and the
// test ray tracer both read this, so a convention lives here exactly once.

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace dimple {

enum class ReflectionMode { Centre, Corrected };

struct Camera {
    glm::vec3 position{0.0f, 1.6f, 6.0f};
    glm::vec3 target{0.0f, 1.0f, 0.0f};
    float fovYDeg = 60.0f;
};

struct Sky {
    glm::vec3 top{0.35f, 0.55f, 0.9f};
    glm::vec3 bottom{0.9f, 0.9f, 0.85f};
};

struct Light {
    glm::vec3 direction{-0.4f, -1.0f, -0.3f}; // the way the light travels; not normalised
    glm::vec3 color{1.0f, 1.0f, 1.0f};
    float ambient = 0.25f;
};

// One mirror: a sphere, its surface and how it reflects.
struct MirrorDesc {
    glm::vec3 center{0.0f, 1.0f, 0.0f};
    float radius = 1.0f;
    float reflectance = 1.0f;
    float tint = 1.0f;     // strength of the grey that grows as mapped normals depart
    std::string normalMap; // empty: the shipped flat map
    ReflectionMode reflections = ReflectionMode::Corrected;
};

enum class Shape { Plane, Box, Sphere };

struct Checker {
    glm::vec3 color{0.2f, 0.2f, 0.2f};
    float size = 1.0f;
};

struct Orbit {
    glm::vec3 center{0.0f};
    glm::vec3 axis{0.0f, 1.0f, 0.0f};
    float periodS = 10.0f;
};

struct Object {
    Shape shape = Shape::Box;
    glm::vec3 center{0.0f};
    // Plane: {x extent, unused, z extent}; box: full extents; sphere: unused.
    glm::vec3 size{1.0f};
    float radius = 0.5f; // sphere only
    glm::vec3 color{0.8f};
    std::optional<Checker> checker; // plane only
    bool unlit = false;
    std::optional<Orbit> orbit;
};

struct Scene {
    Camera camera;
    Sky sky;
    Light light;
    // Always at least one; the JSON `ball` fills the first. The renderer,
    // picking and projectiles walk the list, and an index into it names a
    // mirror everywhere (EditCommand, Impact).
    std::vector<MirrorDesc> mirrors{MirrorDesc{}};
    std::vector<Object> objects;
};

// Object -> world for the mirror's unit-sphere mesh.
glm::mat4 mirrorModel(const MirrorDesc& mirror);

// Where an object's centre is at time t: orbits turn counter-clockwise seen
// from the axis tip, one turn per period, starting at `center`.
glm::vec3 objectCenterAt(const Object& object, double timeS);

// Radius of a sphere that bounds the object around its centre (for culling).
float boundingRadius(const Object& object);

// The built-in demo scene: no files needed.
Scene demoScene();

} // namespace dimple
