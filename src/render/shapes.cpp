#include "render/shapes.h"

#include "bindings.h"
#include "core/color.h"
#include "core/hash.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace dimple::render {

namespace {

// Sphere levels: the full mesh, and meshoptimizer's simplifications to a
// quarter and a sixteenth of its triangles, chosen by the radius in pixels a
// sphere has in the view being drawn. On llvmpipe a crowd of full spheres is
// vertex-bound; below these radii the coarser silhouette is within a pixel.
constexpr std::array<float, 2> kSphereLodRatios{0.25f, 0.0625f};
constexpr float kSphereLod1BelowPx = 48.0f;
constexpr float kSphereLod2BelowPx = 12.0f;

LevelledMesh singleLevel(Mesh mesh) {
    const IndexRange all{0, std::uint32_t(mesh.indices.size())};
    return {std::move(mesh), {{all}, {}}};
}

// The unit mesh's scale for the object's size.
glm::vec3 scaleOf(const Object& o) {
    switch (o.shape) {
    case Shape::Plane: return {o.size.x, 1.0f, o.size.z};
    case Shape::Box: return o.size;
    case Shape::Sphere: return glm::vec3(o.radius);
    case Shape::Model: return o.scale;
    }
    return o.size;
}

MaterialBlock materialOf(const Object& o) {
    MaterialBlock m{};
    m.baseColor = glm::vec4(srgbToLinear(o.color), 1.0f);
    m.checker =
        o.checker ? glm::vec4(srgbToLinear(o.checker->color), o.checker->size) : glm::vec4(0.0f, 0.0f, 0.0f, 0.0f);
    m.params = glm::uvec4(o.unlit ? MATERIAL_UNLIT : MATERIAL_LAMBERT, 0, 0, 0);
    return m;
}

std::uint32_t lightKind(LightType type) {
    switch (type) {
    case LightType::Directional: return LIGHT_DIRECTIONAL;
    case LightType::Point: return LIGHT_POINT;
    case LightType::Spot: return LIGHT_SPOT;
    }
    return LIGHT_DIRECTIONAL;
}

// Zero where a kind has no use for a field, so that the bytes the capture
// hashes change only with what lights the scene.
LightBlock lightBlockOf(const Light& light) {
    LightBlock b{};
    b.color = glm::vec4(srgbToLinear(light.color) * light.intensity, 1.0f);
    b.params = glm::uvec4(lightKind(light.type), 0, 0, 0);
    if (light.type != LightType::Point) b.toLight = glm::vec4(-glm::normalize(light.direction), 0.0f);
    if (light.type != LightType::Directional) b.position = glm::vec4(light.position, light.range);
    if (light.type == LightType::Spot) {
        // KHR_lights_punctual's smooth cone; the floor keeps equal cones (a
        // glTF file may give them) a hard edge rather than a division by zero.
        const float cosOuter = std::cos(glm::radians(light.outerConeDeg));
        const float cosInner = std::cos(glm::radians(light.innerConeDeg));
        const float scale = 1.0f / std::max(0.001f, cosInner - cosOuter);
        b.cone = glm::vec4(scale, -cosOuter * scale, 0.0f, 0.0f);
    }
    return b;
}

} // namespace

std::uint32_t meshOf(Shape shape) {
    switch (shape) {
    case Shape::Plane: return kPlaneMesh;
    case Shape::Box: return kBoxMesh;
    case Shape::Sphere: return kSphereMesh;
    case Shape::Model: break; // drawn from its asset's meshes, not a built-in one
    }
    assert(false && "meshOf: no built-in mesh for a model");
    return kBoxMesh;
}

std::vector<LevelledMesh> builtinMeshes() {
    LodMesh sphere = buildLods(makeUvSphere(48, 24), kSphereLodRatios);
    std::vector<LevelledMesh> meshes;
    meshes.push_back(singleLevel(makePlane()));
    meshes.push_back(singleLevel(makeBox()));
    meshes.push_back({std::move(sphere.mesh), {std::move(sphere.lods), {kSphereLod1BelowPx, kSphereLod2BelowPx}}});
    return meshes;
}

std::uint64_t instanceLook(std::uint32_t mesh, const MaterialBlock& material, const glm::mat4& model) {
    const std::uint64_t look = hashBytes(&material, sizeof(material), hashBytes(&model, sizeof(glm::mat4)));
    return hashBytes(&mesh, sizeof(std::uint32_t), look);
}

void addShape(FrameObjects& frame, const Object& o, double timeS, std::uint64_t id) {
    if (o.shape == Shape::Model) return;
    const glm::vec3 center = objectCenterAt(o, timeS), scale = scaleOf(o);
    InstanceBlock instance;
    instance.model = glm::scale(glm::translate(glm::mat4(1.0f), center), scale);
    // A scale alone: the inverse transpose is the reciprocal scale.
    instance.normal = glm::mat3x4(glm::vec4(1.0f / scale.x, 0, 0, 1), glm::vec4(0, 1.0f / scale.y, 0, 0),
                                  glm::vec4(0, 0, 1.0f / scale.z, 0));
    instance.params = glm::uvec4(std::uint32_t(frame.materials.size()), 0, 0, 0);
    const MaterialBlock material = materialOf(o);
    frame.materials.push_back(material);
    frame.instances.push_back(instance);
    const Sphere bounds{center, boundingRadius(o)};
    // Planes are two-sided; boxes and spheres are closed, so culling
    // their back faces is safe and halves their fill.
    frame.draws.push_back({meshOf(o.shape), o.shape == Shape::Plane, bounds});
    frame.tracked.push_back({id, bounds, instanceLook(frame.draws.back().mesh, material, instance.model)});
}

void addLights(FrameObjects& frame, const Scene& scene) {
    // The first MAX_LIGHTS: what the shaders' light block holds.
    for (const Light& light : scene.lights)
        if (frame.lights.size() < MAX_LIGHTS) frame.lights.push_back(lightBlockOf(light));
}

} // namespace dimple::render
