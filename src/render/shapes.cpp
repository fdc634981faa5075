#include "render/shapes.h"

#include <array>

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

} // namespace

std::uint32_t meshOf(Shape shape) {
    switch (shape) {
    case Shape::Plane: return kPlaneMesh;
    case Shape::Box: return kBoxMesh;
    case Shape::Sphere: return kSphereMesh;
    }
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

} // namespace dimple::render
