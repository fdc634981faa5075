// The capture re-renders only the cube faces in which something changed.
// What a person would notice if that went wrong is a stale reflection: an
// object seen in the mirror where it was a moment ago. So the frames of a
// renderer that has been tracking changes must equal, pixel for pixel, the
// frame of a fresh renderer that captures every face.

#include "gl/gl_fixture.h"
#include "scene/normal_map_file.h"
#include "support/scene_builders.h"

namespace dimple::test {
namespace {

class IncrementalCapture : public GlTest {};

RgbImage freshFrame(const Scene& scene, const FrameRequest& request) {
    render::Renderer fresh({request.cubeSize}, flatNormalMap(64, 32));
    return renderFrame(fresh, scene, request);
}

std::size_t differingBytes(const RgbImage& a, const RgbImage& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) n += a.rgb[i] != b.rgb[i];
    return n;
}

TEST_F(IncrementalCapture, MovingSceneMatchesAFreshCaptureEveryFrame) {
    const Scene scene = demoScene();
    render::Renderer tracking({256}, flatNormalMap(64, 32));
    FrameRequest request{{320, 180}};
    request.cubeSize = 256;
    for (int frame = 0; frame <= 12; ++frame) {
        request.timeS = frame * 0.25;
        const RgbImage incremental = renderFrame(tracking, scene, request);
        if (frame > 0) {
            EXPECT_LT(tracking.lastStats().captureFaces, 6) << "a moving object is not everywhere";
        }
        // Both renderers run the same passes on the same data: any byte
        // that differs is a face that was not re-rendered but should have been.
        EXPECT_EQ(differingBytes(incremental, freshFrame(scene, request)), 0u) << "frame " << frame;
    }
}

constexpr FrameRequest kSmall{{160, 90}, 0.0, ReflectionMode::Corrected, render::MirrorView::Shaded, 256};

TEST_F(IncrementalCapture, StaticSceneCapturesNothingAfterTheFirstFrame) {
    const Scene scene = stillDemoScene();
    render::Renderer tracking({256}, flatNormalMap(64, 32));
    FrameRequest request = kSmall;
    renderFrame(tracking, scene, request);
    EXPECT_EQ(tracking.lastStats().captureFaces, 6);
    for (int frame = 1; frame < 4; ++frame) {
        request.timeS = frame;
        renderFrame(tracking, scene, request);
        EXPECT_EQ(tracking.lastStats().captureFaces, 0);
    }
}

TEST_F(IncrementalCapture, MovingTheMirrorRecapturesEveryFace) {
    Scene scene = stillDemoScene();
    render::Renderer tracking({256}, flatNormalMap(64, 32));
    const FrameRequest request = kSmall;
    renderFrame(tracking, scene, request);
    scene.ball.center.x += 0.2f;
    const RgbImage moved = renderFrame(tracking, scene, request);
    EXPECT_EQ(tracking.lastStats().captureFaces, 6);
    EXPECT_EQ(differingBytes(moved, freshFrame(scene, request)), 0u);
}

// One layered pass per capture must give the texels one pass per face does:
// the same vertices through the same matrices, only routed by gl_Layer.
// Compared through the frames, with the camera close enough that the mirror
// fills most of them and reads all around the cube, and on moving frames, so
// that some captures draw only some faces.
TEST_F(IncrementalCapture, LayeredCaptureGivesTheFramesOnePassPerFaceDoes) {
    if (!render::layeredDrawSupported()) GTEST_SKIP() << "no GL_ARB_shader_viewport_layer_array";
    Scene scene = demoScene();
    scene.camera.position = scene.ball.center + glm::vec3(0.3f, 0.4f, 2.2f);
    scene.camera.target = scene.ball.center;
    render::Renderer faces({256, CaptureMethod::Faces}, flatNormalMap(64, 32));
    render::Renderer layered({256, CaptureMethod::Layered}, flatNormalMap(64, 32));
    FrameRequest request{{240, 240}};
    request.cubeSize = 256;
    for (int frame = 0; frame <= 6; ++frame) {
        request.timeS = frame * 0.4;
        const RgbImage a = renderFrame(faces, scene, request);
        const RgbImage b = renderFrame(layered, scene, request);
        EXPECT_EQ(layered.lastStats().captureMethod, CaptureMethod::Layered);
        EXPECT_EQ(layered.lastStats().captureFaces, faces.lastStats().captureFaces);
        EXPECT_EQ(differingBytes(a, b), 0u) << "frame " << frame;
    }
    // Fewer draws: one per group for all the faces, where one pass per face
    // repeats them for each.
    EXPECT_LT(layered.lastStats().drawCalls, faces.lastStats().drawCalls);
}

} // namespace
} // namespace dimple::test
