#pragma once
// Coarser versions of a mesh for objects that cover few pixels, made by
// meshoptimizer's simplifier. Every level indexes the same vertices, so the
// levels share one vertex buffer and keep the original's exact normals.

#include "scene/mesh.h"

#include <span>
#include <vector>

namespace dimple {

struct IndexRange {
    std::uint32_t first;
    std::uint32_t count;
};

struct LodMesh {
    Mesh mesh;                    // indices of every level, one after another
    std::vector<IndexRange> lods; // lods[0] is the mesh as given
};

// One level per ratio (fraction of the original triangles to aim for).
LodMesh buildLods(Mesh base, std::span<const float> ratios);

} // namespace dimple
