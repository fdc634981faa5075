#pragma once
// Draws the scene's objects and sky for one view: the main camera or one
// face of the mirror's capture. Objects of one shape share a mesh and are
// drawn instanced, culled per view on the CPU, so draw calls do not grow
// with the object count.

#include "core/capture_tracker.h"
#include "gl/object.h"
#include "render/frame.h"
#include "render/gpu_mesh.h"
#include "scene/mesh_lod.h"

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace dimple::render {

struct ObjectInstance {
    glm::vec4 center;  // xyz, w checker cell size (0: none)
    glm::vec4 scale;   // xyz, w 1 when unlit
    glm::vec4 color;   // linear
    glm::vec4 checker; // linear
};
static_assert(sizeof(ObjectInstance) == 64);

// Whether this GL can send a vertex to a layer (GL_ARB_shader_viewport_layer_array),
// which the layered capture needs.
bool layeredDrawSupported();

class ScenePass {
public:
    static constexpr int kShapes = 3; // Shape::Plane, Box, Sphere
    // Instanced draws per view: plane, box, and the sphere at three levels of detail.
    static constexpr int kGroups = 5;
    // Views drawn per frame at most: the main camera and six cube faces.
    static constexpr int kMaxViews = 7;

    // layered: build what drawLayered needs (a program llvmpipe takes a
    // while to compile), for a capture that may draw that way.
    explicit ScenePass(bool layered = false);

    // Places every object at the frame's time; call once per frame.
    void update(const Scene& scene, double timeS, std::span<const Object> transient = {});

    // Objects at their current places and looks, for the capture's change tracking.
    const std::vector<TrackedObject>& tracked() const { return tracked_; }

    // Draws into the bound framebuffer, whose viewport is already set.
    void draw(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);
    // The objects of several cube faces in one draw per group, into the
    // bound layered framebuffer; UBO_CUBE_FACES must say which faces, in
    // this order. The sky is then drawn per face (drawSky). Only for a
    // pass built `layered`.
    void drawLayered(std::span<const View> faces, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);
    void drawSky(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats);

private:
    void reserve(std::size_t objects);
    // Culls into visible_ and uploads the survivors, group after group, to
    // the next region of the instance buffer; returns each group's first instance.
    template <typename Visible> std::array<std::size_t, kGroups> stage(const View& lodView, Visible&& visible);
    // Each instance drawn `repeat` times over (the layered capture's faces).
    void drawGroups(const gl::Program& program, const std::array<std::size_t, kGroups>& first, int repeat,
                    FrameStats& stats);
    int groupOf(std::size_t instance, const View& view) const;

    std::array<GpuMesh, kShapes> meshes_;
    std::array<IndexRange, kGroups> groupRanges_{};
    std::array<int, kGroups> groupShape_{};
    gl::Program objectProgram_;
    std::optional<gl::Program> layeredProgram_;
    gl::Program skyProgram_;
    gl::VertexArray emptyVao_;
    gl::Buffer instanceBuffer_;
    std::size_t capacity_ = 0; // instances per view region
    int nextRegion_ = 0;

    std::vector<ObjectInstance> instances_; // sorted by shape
    std::vector<TrackedObject> tracked_;    // parallel to instances_
    std::array<std::size_t, kShapes + 1> shapeBegin_{};
    std::array<std::vector<ObjectInstance>, kGroups> visible_;
    std::vector<ObjectInstance> staging_;
};

} // namespace dimple::render
