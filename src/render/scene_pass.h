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

#include <optional>
#include <span>
#include <vector>

namespace dimple::render {

// Whether this GL can send a vertex to a layer (GL_ARB_shader_viewport_layer_array),
// which the layered capture needs.
bool layeredDrawSupported();

class ScenePass {
public:
    // Views drawn per frame at most: the main camera and six cube faces.
    static constexpr int kMaxViews = 7;

    // layered: build what drawLayered needs (a program llvmpipe takes a
    // while to compile), for a capture that may draw that way.
    explicit ScenePass(bool layered = false);

    // Places every object at the frame's time and uploads the frame's
    // instances, materials and lights; call once per frame. The scene's
    // glTF models are uploaded on the first call and whenever the list
    // names other assets.
    void update(const Scene& scene, double timeS, std::span<const Object> transient = {});

    // Objects at their current places and looks, for the capture's change tracking.
    const std::vector<TrackedObject>& tracked() const { return frame_.tracked; }
    // Changes with anything in the light list, which lights every face.
    std::uint64_t lightsLook() const;

    // Draws into the bound framebuffer, whose viewport is already set;
    // returns the triangles it drew.
    long long draw(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);
    // The scene file's shapes of several cube faces in one draw per item,
    // into the bound layered framebuffer; UBO_CUBE_FACES must say which
    // faces, in this order. The glTF models and the sky are then drawn per
    // face (drawModelsAndSky): models have no layered program, as the
    // layered capture may go. Only for a pass built `layered`.
    void drawLayered(std::span<const View> faces, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);
    void drawModelsAndSky(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);

    // Milliseconds the models' uploads took, all of them.
    double modelUploadMs() const { return models_.uploadMs(); }

private:
    // Culls into draws_ and uploads the survivors' indices to the next
    // region of the visible-index buffer; returns the region's first entry.
    std::size_t stage(const View& lodView, std::span<const Frustum> visibleIn);
    // The staged items, each instance drawn `repeat` times over (the layered
    // capture's faces): the built-in meshes' with `shapes` (none if null),
    // the models' with the model program if `withModels`. Returns the triangles.
    long long drawItems(const gl::Program* shapes, bool withModels, std::size_t first, int repeat, FrameStats& stats);
    void drawSky(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);
    void rebuildDraws();
    const GpuMesh& mesh(std::uint32_t index) const;

    std::vector<GpuMesh> meshes_;
    std::vector<MeshLevels> builtinLevels_;
    SceneModels models_;
    ViewDraws draws_;
    gl::Program objectProgram_;
    gl::Program modelProgram_;
    std::optional<gl::Program> layeredProgram_;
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
