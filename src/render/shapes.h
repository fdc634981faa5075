#pragma once
// The scene file's shapes and light as draw data: the plane, box and
// sphere are built-in meshes, the first of every ScenePass's, each Object
// is an instance of one with a material of its own, and the light is the
// first of the light list.

#include "render/draw_items.h"
#include "scene/scene.h"

namespace dimple::render {

// Mesh indices of the built-in meshes, in the order builtinMeshes() makes them.
enum BuiltinMesh : std::uint32_t { kPlaneMesh, kBoxMesh, kSphereMesh, kBuiltinMeshCount };

std::uint32_t meshOf(Shape shape);

struct LevelledMesh {
    Mesh mesh; // the indices of every level, one after another
    MeshLevels levels;
};

// The unit plane, box and sphere (scene/mesh.h); the sphere with coarser
// levels for spheres that cover few pixels.
std::vector<LevelledMesh> builtinMeshes();

// What the capture's change tracking compares of an instance besides its bounds.
std::uint64_t instanceLook(std::uint32_t mesh, const MaterialBlock& material, const glm::mat4& model);

// Appends each object, placed at time t, and its material.
void addShapes(FrameObjects& frame, std::span<const Object> objects, double timeS);

void addLights(FrameObjects& frame, const Scene& scene);

} // namespace dimple::render
