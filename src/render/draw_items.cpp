#include "render/draw_items.h"

#include "render/frame.h"

#include <cassert>

namespace dimple::render {

namespace {

// Two groups per level of a mesh: culled, then two-sided.
constexpr std::uint32_t kSides = 2;

} // namespace

void FrameObjects::clear() {
    instances.clear();
    draws.clear();
    tracked.clear();
    materials.clear();
    lights.clear();
}

ViewDraws::ViewDraws(std::vector<MeshLevels> meshes) : meshes_(std::move(meshes)) {
    std::uint32_t levels = 0;
    for (const MeshLevels& m : meshes_) {
        assert(!m.lods.empty() && m.coarserBelowPx.size() + 1 == m.lods.size());
        firstLevel_.push_back(levels);
        levels += std::uint32_t(m.lods.size());
    }
    groups_.resize(levels * kSides);
}

std::uint32_t ViewDraws::lodOf(const InstanceDraw& instance, const View& view) const {
    const std::vector<float>& below = meshes_[instance.mesh].coarserBelowPx;
    if (below.empty()) return 0;
    const Sphere& b = instance.bounds;
    const float distance = glm::distance(b.center, view.eye);
    const float radiusPx = distance > b.radius ? view.focalPx * b.radius / distance : 1e9f;
    std::uint32_t lod = 0;
    while (lod < below.size() && radiusPx < below[lod]) ++lod;
    return lod;
}

void ViewDraws::build(std::span<const InstanceDraw> instances, const View& view) {
    for (auto& group : groups_) group.clear();
    for (std::size_t i = 0; i < instances.size(); ++i) {
        const InstanceDraw& instance = instances[i];
        if (!intersects(view.frustum, instance.bounds)) continue;
        const std::uint32_t group =
            (firstLevel_[instance.mesh] + lodOf(instance, view)) * kSides + instance.doubleSided;
        groups_[group].push_back(std::uint32_t(i));
    }
    items_.clear();
    visible_.clear();
    for (std::uint32_t mesh = 0; mesh < meshes_.size(); ++mesh)
        for (std::uint32_t lod = 0; lod < meshes_[mesh].lods.size(); ++lod)
            for (std::uint32_t side = 0; side < kSides; ++side) {
                const std::vector<std::uint32_t>& group = groups_[(firstLevel_[mesh] + lod) * kSides + side];
                if (group.empty()) continue;
                items_.push_back({mesh, lod, side == 1, std::uint32_t(visible_.size()), std::uint32_t(group.size())});
                visible_.insert(visible_.end(), group.begin(), group.end());
            }
}

} // namespace dimple::render
