#pragma once
// What one frame is drawn from. The renderer reads this and nothing else:
// no input, no clocks, so the headless and windowed paths draw the same.

#include "core/view_math.h"
#include "gl/uniform_slots.h"
#include "render/uniforms.h"
#include "scene/scene.h"

#include <cstdint>
#include <span>

namespace dimple::render {

enum class MirrorView { Shaded, Normals };

struct View {
    glm::vec3 eye;
    glm::mat4 view;
    glm::mat4 proj;
    glm::mat4 viewProj;
    Frustum frustum;
    int uniformSlot; // which slot of FrameContext::views holds this view's block
    float focalPx;   // pixels per unit of tangent at the view's centre: picks levels of detail
};

View makeView(glm::vec3 eye, const glm::mat4& view, const glm::mat4& proj, int uniformSlot, int heightPx);
ViewBlock viewBlock(const View& view);

// The camera a person or a command line asks for.
struct CameraPose {
    glm::vec3 position;
    glm::vec3 forward; // need not be unit
    float fovYDeg;
};

inline constexpr float kMainNearPlane = 0.05f;

struct FrameContext {
    const Scene& scene;
    double timeS;
    CameraPose camera;
    glm::ivec2 size;
    MirrorView mirrorView = MirrorView::Shaded;
    ReflectionMode reflections = ReflectionMode::Corrected;
    bool drawBall = true;
    // Objects that exist for this frame only (projectiles in flight), drawn
    // and reflected like the scene's own.
    std::span<const Object> transientObjects = {};
    // One per transient object, the same for it from frame to frame
    // (Projectiles' serials), so the capture tracks it as it moves; empty:
    // by its place in the list, for a single frame.
    std::span<const std::uint64_t> transientIds = {};
    // Where in each pixel this frame samples, from the pixel's centre in
    // pixels: one sample of a supersampled frame (render/supersampler.h).
    glm::vec2 jitterPx{0.0f};
    // The mirror samples its environment by each pixel's footprint, from a
    // mipmapped cube, rather than at one point (CubeCapture's mipmapped).
    bool footprintReflections = false;
};

// Milliseconds per pass, measured as the renderer's timing mode says.
struct PassTimes {
    double capture = 0, main = 0, mirror = 0, present = 0;
};

struct FrameStats {
    PassTimes ms;
    int drawCalls = 0;
    long long triangles = 0; // drawn in the main view, the capture's left out
    int captureFaces = 0;
    // Of those faces, the texels cleared and drawn again (CaptureTracker::staleTexels).
    long long captureTexels = 0;
    int cubeSize = 0;
    bool mirrorReused = false; // the mirror's pixels were last frame's (render/mirror_reuse.h)
};

} // namespace dimple::render
