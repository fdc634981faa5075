#pragma once
// The scene file's shapes as draw data: the plane, box and sphere are
// built-in meshes, the first of every ScenePass's, and each Object is an
// instance of one.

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

} // namespace dimple::render
