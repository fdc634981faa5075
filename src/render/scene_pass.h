#pragma once
// Draws the scene's objects and sky for one view: the main camera or one
// face of the mirror's capture. Objects are instances of meshes, culled per
// view on the CPU and drawn as draw items (render/draw_items.h), one
// instanced draw each, so draw calls do not grow with the object count.
//
// The frame's instances, materials and lights are uploaded once, as shader
// storage; each view uploads only the indices of the instances it sees,
// which its draws read as an instance attribute.

#include "core/capture_tracker.h"
#include "gl/dynamic_buffer.h"
#include "gl/object.h"
#include "render/draw_items.h"
#include "render/frame.h"
#include "render/gpu_mesh.h"
#include "render/models.h"

#include <span>
#include <vector>

namespace dimple::render {

class ScenePass {
public:
    // Views drawn per frame at most: the main camera and six cube faces.
    static constexpr int kMaxViews = 7;

    ScenePass();

    // Places every object at the frame's time and uploads the frame's
    // instances, materials and lights; call once per frame. The scene's
    // glTF models are uploaded on the first call and whenever the list
    // names other assets. transientIds: one per transient object, the same
    // from frame to frame for the same object (a projectile's serial), or
    // none to number them by their place in the list.
    void update(const Scene& scene, double timeS, std::span<const Object> transient = {},
                std::span<const std::uint64_t> transientIds = {});

    // Objects at their current places and looks, for the capture's change tracking.
    const std::vector<TrackedObject>& tracked() const { return frame_.tracked; }
    // Changes with anything in the light list, which lights every face.
    std::uint64_t lightsLook() const;

    // Draws into the bound framebuffer, whose viewport is already set;
    // returns the triangles it drew.
    long long draw(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);

    // Milliseconds the models' uploads took, all of them.
    double modelUploadMs() const { return models_.uploadMs(); }

private:
    // Culls into draws_ and uploads the survivors' indices to the next
    // region of the visible-index buffer; returns the region's first entry.
    std::size_t stage(const View& view);
    // The staged items from `begin` to `end`, built-in meshes with the
    // object program and models with the model program. Returns the triangles.
    long long drawItems(std::size_t first, std::size_t begin, std::size_t end, FrameStats& stats);
    void drawSky(FrameStats& stats);
    void rebuildDraws();
    const GpuMesh& mesh(std::uint32_t index) const;

    std::vector<GpuMesh> meshes_;
    std::vector<MeshLevels> builtinLevels_;
    SceneModels models_;
    ViewDraws draws_;
    gl::Program objectProgram_;
    gl::Program modelProgram_;
    gl::Program skyProgram_;
    gl::VertexArray emptyVao_;
    gl::DynamicBuffer instances_{"object instances"};
    gl::DynamicBuffer materials_{"object materials"};
    gl::DynamicBuffer lights_{"lights"};
    gl::DynamicBuffer visible_{"visible instance indices"};
    std::size_t regionSize_ = 0; // indices per view region
    int nextRegion_ = 0;

    FrameObjects frame_;
};

} // namespace dimple::render
