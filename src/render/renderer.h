#pragma once
// The frame, as a readable sequence of passes:
//   capture (the environment around the mirror, the faces that changed),
//   mirror (the reflective body, or last frame's pixels of it when nothing
//   it shows changed), main (the scene, behind the mirror's depth), present
//   (the frame, already sRGB codes, copied into the target).
// Crater stamps run between frames, when commands ask for them.

#include "render/cube_capture.h"
#include "render/frame.h"
#include "render/mirror_mesh_pass.h"
#include "render/mirror_pass.h"
#include "render/mirror_reuse.h"
#include "render/normal_map.h"
#include "render/offscreen_target.h"
#include "render/present_pass.h"
#include "render/scene_pass.h"
#include "sim/mesh_bvh.h"
#include "sim/picking.h"

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace dimple::render {

enum class Timing {
    Off,     // no measurement, no stalls
    Finish,  // glFinish around each pass: the only honest clock on llvmpipe
    Queries, // a GL_TIME_ELAPSED query around each pass, read after the frame: the GPU's own clock, no stalls between
};

struct RendererOptions {
    // Implicit, so that {size} reads as it always has.
    RendererOptions(int cubeSize = 0) : cubeSize(cubeSize) {}

    int cubeSize = 0; // 0: auto, from the mirror's size on screen
    // Pixels a side of the blocks that share a corrected search; 1: every pixel searches.
    int mirrorSearchScale = kMirrorSearchScale;
};

class Renderer {
public:
    // One mirror for each map, in Scene::mirrors' order: each frame's scene
    // must list as many. A mirror takes its body from `bodies` (a mesh
    // mirror's MirrorDesc::mesh), the sphere where that has no mesh or
    // lists fewer.
    Renderer(const RendererOptions& options, std::span<const NormalMapImage> normalMaps,
             std::span<const MirrorDesc> bodies = {});
    // A scene of one mirror.
    Renderer(const RendererOptions& options, const NormalMapImage& normalMap, const MirrorDesc& body = {})
        : Renderer(options, std::span(&normalMap, 1), std::span(&body, 1)) {}
    // The BVH refers to the mesh beside it, and editors, stamps and guns
    // to the BVH: the renderer stays where it was made.
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void render(const FrameContext& frame, const RenderTarget& target);

    std::size_t mirrorCount() const { return mirrors_.size(); }
    NormalMap& normalMap(std::size_t mirror) { return mirrors_.at(mirror).normalMap; }
    // A mirror's mesh, through its BVH (mirrorBvh(m).mesh()), built once:
    // picking, projectiles and the crater stamp all query it.
    const MeshBvh& mirrorBvh(std::size_t mirror) const { return mirrors_.at(mirror).bvh; }
    // Every mirror as picking and projectiles take them, placed as in the scene.
    std::vector<MirrorBody> mirrorBodies(const Scene& scene) const;
    const FrameStats& lastStats() const { return stats_; }
    // Milliseconds spent uploading the scene's glTF models (meshes, textures), all told.
    double modelUploadMs() const { return scene_.modelUploadMs(); }
    void setTiming(Timing timing) { timing_ = timing; }
    // 0: auto. A fixed size otherwise.
    void setCubeSize(int size);
    int cubeSize(std::size_t mirror) const { return mirrors_.at(mirror).capture->size(); }
    // What a mirror reflects, as last captured.
    const CubeCapture& capture(std::size_t mirror) const { return *mirrors_.at(mirror).capture; }
    // Every face of every cube is captured again next frame (after edits the tracker cannot see).
    void invalidateCapture();
    // Every face, every texel, every frame: the cost that capturing only
    // what changed saves, for a person to compare in the panel.
    void setRecaptureEverything(bool everything) { recaptureEverything_ = everything; }

    // A mirror's placement and look, from its scene entry.
    static MirrorParams mirrorParams(const MirrorDesc& mirror);

private:
    void ensureMainTarget(int width, int height);
    struct Mirror;
    void chooseCubeSize(Mirror& mirror, const MirrorDesc& desc, const FrameContext& frame);
    void capture(Mirror& mirror, const MirrorParams& params, std::uint64_t sceneHash);
    void drawMirror(Mirror& mirror, const MirrorParams& params, const FrameContext& frame, const View& camera,
                    const ViewBlock& cameraBlock);
    void replaceCapture(Mirror& mirror, int size, bool mipmapped);
    enum Pass { kCapture, kMain, kMirror, kPresent, kPasses };
    // Into stats_, as the timing mode says.
    template <typename F> void timed(Pass pass, F&& draw);
    void readQueries();

    // What one mirror owns: its surface (mesh, BVH, normal map), the
    // environment captured around it and what decides when to capture it
    // again, and its shaded pixels kept for reuse. The passes and the frame
    // are shared: each mirror of the scene holds one of these.
    struct Mirror {
        Mirror(int cubeSize, const NormalMapImage& normalMap, const MirrorDesc* body);
        Mesh mesh;
        MeshBvh bvh;
        // A mesh mirror's triangles for its pass; none for the sphere, whose pass finds its exact surface.
        std::optional<GpuMesh> surface;
        NormalMap normalMap;
        std::unique_ptr<CubeCapture> capture;
        CaptureTracker tracker;
        std::uint64_t environmentRevision = 0; // bumped by every capture and new cube
        MirrorReuse reuse;
    };

    // Never reallocated once made: each BVH refers to the mesh beside it.
    std::vector<Mirror> mirrors_;
    gl::UniformSlots<ViewBlock> views_;
    gl::Buffer sceneUniforms_;
    ScenePass scene_;
    bool autoCubeSize_ = false;
    bool recaptureEverything_ = false;
    MirrorPass mirrorPass_;
    MirrorMeshPass mirrorMeshPass_;
    PresentPass present_;

    glm::ivec2 mainSize_{0, 0};
    gl::Texture mainColor_;
    gl::Texture mainDepth_;
    gl::Framebuffer mainFramebuffer_;

    Timing timing_ = Timing::Off;
    std::array<gl::Query, kPasses> queries_;
    std::array<bool, kPasses> queried_{};
    FrameStats stats_;
};

// jitterPx moves the image by that much, in pixels, without moving the camera.
View cameraView(const CameraPose& camera, glm::ivec2 size, glm::vec2 jitterPx = glm::vec2(0.0f));

} // namespace dimple::render
