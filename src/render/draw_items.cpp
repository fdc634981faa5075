#include "render/draw_items.h"

#include "render/frame.h"

#include <algorithm>
#include <cassert>

namespace dimple::render {

namespace {

// Four groups per level of a mesh: culled, then two-sided, each
// counter-clockwise then mirrored.
constexpr std::uint32_t kSides = 4;

std::uint32_t sideOf(const InstanceDraw& instance) { return 2 * instance.doubleSided + instance.mirrored; }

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

void ViewDraws::build(std::span<const InstanceDraw> instances, const View& view, std::span<const Frustum> visibleIn) {
    for (auto& group : groups_) group.clear();
    blended_.clear();
    for (std::size_t i = 0; i < instances.size(); ++i) {
        const InstanceDraw& instance = instances[i];
        bool seen = false;
        for (const Frustum& f : visibleIn) seen = seen || intersects(f, instance.bounds);
        if (!seen) continue;
        if (instance.blended) {
            blended_.push_back(std::uint32_t(i));
            continue;
        }
        const std::uint32_t group = (firstLevel_[instance.mesh] + lodOf(instance, view)) * kSides + sideOf(instance);
        groups_[group].push_back(std::uint32_t(i));
    }
    items_.clear();
    visible_.clear();
    for (std::uint32_t mesh = 0; mesh < meshes_.size(); ++mesh)
        for (std::uint32_t lod = 0; lod < meshes_[mesh].lods.size(); ++lod)
            for (std::uint32_t side = 0; side < kSides; ++side) {
                const std::vector<std::uint32_t>& group = groups_[(firstLevel_[mesh] + lod) * kSides + side];
                if (group.empty()) continue;
                items_.push_back(
                    {mesh, lod, side >= 2, std::uint32_t(visible_.size()), std::uint32_t(group.size()), side % 2 == 1});
                visible_.insert(visible_.end(), group.begin(), group.end());
            }
    const auto distance = [&](std::uint32_t i) { return glm::distance(instances[i].bounds.center, view.eye); };
    std::stable_sort(blended_.begin(), blended_.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return distance(a) > distance(b); });
    for (std::uint32_t i : blended_) {
        const InstanceDraw& instance = instances[i];
        items_.push_back({instance.mesh, lodOf(instance, view), instance.doubleSided, std::uint32_t(visible_.size()), 1,
                          instance.mirrored, true});
        visible_.push_back(i);
    }
}

} // namespace dimple::render
