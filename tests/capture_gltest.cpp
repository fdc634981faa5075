// The capture re-renders only the cube faces in which something changed.
// What a person would notice if that went wrong is a stale reflection: an
// object seen in the mirror where it was a moment ago. So the frames of a
// renderer that has been tracking changes must equal, pixel for pixel, the
// frame of a fresh renderer that captures every face.

#include "gl/gl_fixture.h"
#include "render/offscreen_target.h"
#include "scene/normal_map_file.h"
#include "support/scene_builders.h"

namespace dimple::test {
namespace {

class IncrementalCapture : public GlTest {};

// Every texel of a cube, as stored: half floats, bit for bit.
std::vector<std::uint16_t> cubeTexels(GLuint texture, GLenum format, int channels, int size) {
    std::vector<std::uint16_t> texels(std::size_t(size) * std::size_t(size) * 6 * std::size_t(channels));
    glGetTextureImage(texture, 0, format, GL_HALF_FLOAT, GLsizei(texels.size() * sizeof(std::uint16_t)), texels.data());
    return texels;
}

bool sameCube(const render::Renderer& a, const render::Renderer& b, int size) {
    return cubeTexels(a.capture(0).texture(), GL_RGBA, 4, size) ==
               cubeTexels(b.capture(0).texture(), GL_RGBA, 4, size) &&
           cubeTexels(a.capture(0).distanceTexture(), GL_RED, 1, size) ==
               cubeTexels(b.capture(0).distanceTexture(), GL_RED, 1, size);
}

// A cube made again holds nothing, even at a size the tracker last saw: here
// it grows and shrinks back while the normals view skips the capture.
TEST_F(IncrementalCapture, ACubeMadeAgainIsCapturedWhole) {
    const Scene scene = demoScene();
    render::Renderer tracking({128}, flatNormalMap(64, 32));
    FrameRequest request{{160, 90}};
    request.cubeSize = 128;
    renderFrame(tracking, scene, request);
    FrameRequest normals = request;
    normals.view = render::MirrorView::Normals;
    normals.cubeSize = 256;
    renderFrame(tracking, scene, normals);
    normals.cubeSize = 128;
    renderFrame(tracking, scene, normals);
    request.timeS = 0.1;
    renderFrame(tracking, scene, request);
    render::Renderer fresh({128}, flatNormalMap(64, 32));
    renderFrame(fresh, scene, request);
    EXPECT_TRUE(sameCube(tracking, fresh, 128));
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
        render::Renderer fresh({256}, flatNormalMap(64, 32));
        EXPECT_EQ(differingBytes(incremental, renderFrame(fresh, scene, request)), 0u) << "frame " << frame;
        // And the cube itself: the mirror samples only some of its texels,
        // and a rectangle a texel short could hide between them.
        EXPECT_TRUE(sameCube(tracking, fresh, 256)) << "frame " << frame;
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

// The panel's update policy: everything, every frame, for comparison. It
// costs more and shows the same.
TEST_F(IncrementalCapture, RecapturingEverythingDrawsEveryTexelAndShowsTheSame) {
    const Scene scene = stillDemoScene();
    render::Renderer everything({256}, flatNormalMap(64, 32)), changed({256}, flatNormalMap(64, 32));
    everything.setRecaptureEverything(true);
    FrameRequest request = kSmall;
    for (int frame = 0; frame < 3; ++frame) {
        request.timeS = frame;
        const RgbImage a = renderFrame(everything, scene, request), b = renderFrame(changed, scene, request);
        EXPECT_EQ(everything.lastStats().captureFaces, 6);
        EXPECT_EQ(everything.lastStats().captureTexels, 6LL * 256 * 256);
        EXPECT_EQ(differingBytes(a, b), 0u) << "frame " << frame;
    }
    EXPECT_EQ(changed.lastStats().captureFaces, 0) << "the still scene, captured only as it changes";
}

TEST_F(IncrementalCapture, MovingTheMirrorRecapturesEveryFace) {
    Scene scene = stillDemoScene();
    render::Renderer tracking({256}, flatNormalMap(64, 32));
    const FrameRequest request = kSmall;
    renderFrame(tracking, scene, request);
    scene.mirrors[0].center.x += 0.2f;
    const RgbImage moved = renderFrame(tracking, scene, request);
    EXPECT_EQ(tracking.lastStats().captureFaces, 6);
    EXPECT_EQ(differingBytes(moved, renderFrame(scene, request)), 0u);
}

// Three resting shots, then the oldest gone. Tracked by their serials, the
// other two are still themselves: only the face the gone one was in is drawn
// again. Numbered by their place in the list, each would be compared with
// the one before it, and their faces drawn again too.
TEST_F(IncrementalCapture, AGoneProjectileRepaintsOnlyWhereItWas) {
    const Scene scene = stillDemoScene();
    const glm::vec3 c = scene.mirrors[0].center;
    std::vector<Object> shots(3);
    const glm::vec3 along[] = {{3, 0, 0}, {0, 0, 3}, {-3, 0, 0}}; // the +X, +Z and -X faces
    for (std::size_t i = 0; i < shots.size(); ++i) {
        shots[i].shape = Shape::Sphere;
        shots[i].radius = 0.2f;
        shots[i].center = c + along[i];
    }
    const std::uint64_t serials[] = {10, 11, 12};
    const auto frame = [&](std::span<const Object> drawn, std::span<const std::uint64_t> ids) {
        return render::FrameContext{
            scene, 0.0, sceneCamera(scene), {160, 90}, render::MirrorView::Shaded, ReflectionMode::Corrected, true,
            drawn, ids};
    };
    const std::span<const Object> all(shots), rest = all.subspan(1);
    render::OffscreenTarget target(160, 90);
    render::Renderer bySerial({64}, flatNormalMap(64, 32)), byPlace({64}, flatNormalMap(64, 32));
    bySerial.render(frame(all, serials), target.target());
    bySerial.render(frame(rest, std::span(serials).subspan(1)), target.target());
    EXPECT_EQ(bySerial.lastStats().captureFaces, 1) << "the +X face, where the gone one was";
    const std::vector<std::uint8_t> tracked = render::readPixels(target.target());
    byPlace.render(frame(all, {}), target.target());
    byPlace.render(frame(rest, {}), target.target());
    EXPECT_EQ(byPlace.lastStats().captureFaces, 3) << "each shot compared with the one it follows";
    render::Renderer fresh({64}, flatNormalMap(64, 32));
    fresh.render(frame(rest, {}), target.target());
    EXPECT_TRUE(render::readPixels(target.target()) == tracked) << "the same frame as a full capture";
}

} // namespace
} // namespace dimple::test
