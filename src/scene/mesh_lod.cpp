#include "scene/mesh_lod.h"

#include <meshoptimizer.h>

namespace dimple {

LodMesh buildLods(Mesh base, std::span<const float> ratios) {
    LodMesh out;
    const std::vector<std::uint32_t> original = base.indices;
    out.lods.push_back({0, std::uint32_t(original.size())});
    for (float ratio : ratios) {
        std::vector<std::uint32_t> simplified(original.size());
        const auto target = std::size_t(float(original.size()) * ratio) / 3 * 3;
        // A relative error of 1 lets the simplifier reach the target; the
        // caller picks a level by screen size, which bounds the visible error.
        const std::size_t count =
            meshopt_simplify(simplified.data(), original.data(), original.size(), &base.vertices[0].position.x,
                             base.vertices.size(), sizeof(Vertex), target, 1.0f);
        out.lods.push_back({std::uint32_t(base.indices.size()), std::uint32_t(count)});
        base.indices.insert(base.indices.end(), simplified.begin(), simplified.begin() + std::ptrdiff_t(count));
    }
    out.mesh = std::move(base);
    return out;
}

} // namespace dimple
