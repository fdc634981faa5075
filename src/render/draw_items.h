#pragma once
// A view's draws: the frame's visible instances, grouped by what one draw
// call cannot vary between them (the mesh, its level of detail, back-face
// culling, which winding faces front), each group one instanced draw. Everything else an instance has,
// its placement and its material, the shader reads per instance, so colours
// and checkers never split a draw: a crowd of differently coloured boxes is
// one draw per view.

#include "core/capture_tracker.h"
#include "core/view_math.h"
#include "render/uniforms.h"
#include "scene/mesh_lod.h"

#include <cstdint>
#include <span>
#include <vector>

namespace dimple::render {

struct View;

// One mesh's levels of detail as drawn: index ranges into its buffers,
// finest first, and for each coarser level the bounding radius in pixels
// below which an instance takes it.
struct MeshLevels {
    std::vector<IndexRange> lods;
    std::vector<float> coarserBelowPx; // lods.size() - 1 entries, decreasing
};

// What the grouping needs of one instance of the frame.
struct InstanceDraw {
    std::uint32_t mesh;
    bool doubleSided; // the material is seen from behind: no back-face culling
    Sphere bounds;
    bool mirrored = false; // det(model) < 0: clockwise triangles face front
    // Alpha-blended (glTF BLEND): drawn after everything opaque, one by
    // one, farthest first, since blending depends on order.
    bool blended = false;
};

// Everything the scene pass draws in one frame, placed: built and uploaded
// once a frame, then drawn from every view. Instances refer to materials by
// index; the three lists per instance run in parallel.
struct FrameObjects {
    std::vector<InstanceBlock> instances;
    std::vector<InstanceDraw> draws;
    std::vector<TrackedObject> tracked;
    std::vector<MaterialBlock> materials;
    std::vector<LightBlock> lights;

    void clear();
};

struct DrawItem {
    std::uint32_t mesh;
    std::uint32_t lod;
    bool doubleSided;
    std::uint32_t firstInstance; // into ViewDraws::visible()
    std::uint32_t count;
    bool mirrored = false;
    bool blended = false;
};

class ViewDraws {
public:
    ViewDraws() = default;
    explicit ViewDraws(std::vector<MeshLevels> meshes);

    // The instances whose bounds meet any of the frusta, as draw items at
    // the levels of detail `view` sees them at. Items come in mesh order,
    // then level, culled before two-sided, each counter-clockwise before
    // mirrored; within one, instances keep the frame's order. Blended
    // instances come last, an item each, farthest from the eye first.
    void build(std::span<const InstanceDraw> instances, const View& view, std::span<const Frustum> visibleIn);

    const std::vector<DrawItem>& items() const { return items_; }
    // Indices into the frame's instances, item after item.
    const std::vector<std::uint32_t>& visible() const { return visible_; }
    const MeshLevels& levels(std::uint32_t mesh) const { return meshes_[mesh]; }

private:
    std::uint32_t lodOf(const InstanceDraw& instance, const View& view) const;

    std::vector<MeshLevels> meshes_;
    std::vector<std::uint32_t> firstLevel_; // per mesh: its level 0 among every mesh's levels
    std::vector<std::vector<std::uint32_t>> groups_;
    std::vector<std::uint32_t> blended_;
    std::vector<DrawItem> items_;
    std::vector<std::uint32_t> visible_;
};

} // namespace dimple::render
