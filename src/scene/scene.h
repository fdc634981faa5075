#pragma once
// The scene description: what a scene file says, in the file's own units.
// Right-handed, +Y up, metres, colours sRGB in 0..1. The renderer and the
// test ray tracer both read this, so a convention lives here exactly once.

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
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

enum class LightType { Directional, Point, Spot };

// The scene file's `light` (one directional light) or an entry of `lights`,
// or a glTF file's KHR_lights_punctual light once placed. Units are the
// scene's: a white Lambert surface square on to a directional light of
// colour c and intensity 1 shows c, as it always has; a glTF light's lux or
// candela are divided by pi on the way in, which is the same convention
// under the glTF BRDF's diffuse albedo / pi. A point or spot light's
// radiance is that over d^2, d in metres, times KHR_lights_punctual's range
// window and cone (shaders/lights.glsl; the README's Lights).
struct Light {
    LightType type = LightType::Directional;
    glm::vec3 direction{-0.4f, -1.0f, -0.3f}; // directional and spot: the way the light travels; not normalised
    glm::vec3 color{1.0f, 1.0f, 1.0f};        // sRGB, as every colour of the scene file
    float intensity = 1.0f;
    glm::vec3 position{0.0f}; // point and spot
    float range = 0.0f;       // point and spot: where the glTF falloff window reaches zero; 0: no window
    float innerConeDeg = 0.0f, outerConeDeg = 45.0f; // spot only, half-angles
};

struct MirrorMesh; // scene/mirror_mesh.h

// ball.mesh or --mirror-mesh: a glTF file's mesh as the mirror's body,
// placed like a gltf object (scale, then the rotations, then the move).
struct MirrorMeshSource {
    std::string path; // as resolved against the scene file's folder
    std::string node; // empty: the file's only mesh
    glm::vec3 position{0.0f};
    glm::vec3 rotationDeg{0.0f}; // about world X, then world Y, then world Z
    glm::vec3 scale{1.0f};
    std::optional<glm::vec3> captureCenter; // world; unset: the placed mesh's bounding-box centre
};

// One mirror: a sphere or a mesh, its surface and how it reflects.
struct MirrorDesc {
    // The sphere's centre and radius. A mesh mirror's are worked out when it
    // loads (loadMirrorBody): its capture centre and a radius about it that
    // reaches the whole mesh, so what sizes and places the cube serves both.
    glm::vec3 center{0.0f, 1.0f, 0.0f};
    float radius = 1.0f;
    std::optional<MirrorMeshSource> meshSource;
    std::shared_ptr<const MirrorMesh> mesh; // loaded from meshSource; null: the sphere
    // ball.normal_map_size: the flat map's size when no file gives one;
    // unset: kDefaultNormalMapWidth wide, 2:1 for the sphere, square for a mesh.
    std::optional<glm::ivec2> normalMapSize;
    float reflectance = 1.0f;
    float tint = 1.0f;     // strength of the grey that grows as mapped normals depart
    std::string normalMap; // empty: the shipped flat map
    ReflectionMode reflections = ReflectionMode::Corrected;
};

// A Model is a glTF file's default scene, placed as one object.
enum class Shape { Plane, Box, Sphere, Model };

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
    // Model only: which of Scene::models, placed by objectPlacement.
    std::uint32_t model = 0;
    glm::vec3 rotationDeg{0.0f}; // about world X, then world Y, then world Z
    glm::vec3 scale{1.0f};
};

struct GltfAsset;

// A glTF file the scene draws: loaded once, however many objects name it.
struct SceneModel {
    std::string path; // as resolved against the scene file's folder
    std::shared_ptr<const GltfAsset> asset;
};

struct Scene {
    Camera camera;
    Sky sky;
    float ambient = 0.25f; // the light every lit surface gets from all around, a fraction of its colour
    std::vector<Light> lights{Light{}};
    // Always at least one; the JSON `ball` fills the first. The renderer,
    // picking and projectiles walk the list, and an index into it names a
    // mirror everywhere (EditCommand, Impact).
    std::vector<MirrorDesc> mirrors{MirrorDesc{}};
    std::vector<Object> objects;
    std::vector<SceneModel> models;
};

// Object -> world for the mirror's mesh: the unit sphere's, or a mesh
// mirror's rigid placement (its scale is in its vertices).
glm::mat4 mirrorModel(const MirrorDesc& mirror);
// Metres per object-space unit, what craters are sized by: the sphere's radius, 1 for a mesh.
float mirrorMetresPerUnit(const MirrorDesc& mirror);

// Where an object's centre is at time t: orbits turn counter-clockwise seen
// from the axis tip, one turn per period, starting at `center`.
glm::vec3 objectCenterAt(const Object& object, double timeS);

// Object -> world for a Model at time t: scale, then the rotations, then the
// move to its centre at t.
glm::mat4 objectPlacement(const Object& object, double timeS);

// Radius of a sphere that bounds the object around its centre (for culling).
// A Model's comes from its asset's bounds: pass the scene's models.
float boundingRadius(const Object& object, const std::vector<SceneModel>& models = {});

// The built-in demo scene: no files needed.
Scene demoScene();

} // namespace dimple
