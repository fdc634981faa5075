// A still frame puts the mirror's last pixels back instead of shading them
// again (render/mirror_reuse.h). What a person would see go wrong is a stale
// mirror: a dent that does not show, a reflection that does not follow the
// camera or a moving object. So each thing the mirror is drawn from must
// have it shaded again, and every frame, reused or not, must equal the frame
// of a fresh renderer, which has nothing to reuse.

#include "gl/gl_fixture.h"
#include "render/surface_edits.h"
#include "scene/normal_map_file.h"
#include "sim/picking.h"
#include "support/scene_builders.h"

#include <functional>
#include <ostream>

namespace dimple::test {
namespace {

class MirrorReuseTest : public GlTest {};

constexpr FrameRequest kSmall{{160, 90}, 0.0, ReflectionMode::Corrected, render::MirrorView::Shaded, 64};

NormalMapImage startingMap() { return flatNormalMap(256, 128); }

RgbImage freshFrame(const Scene& scene, const FrameRequest& request) {
    render::Renderer fresh({request.cubeSize}, startingMap());
    return renderFrame(fresh, scene, request);
}

TEST_F(MirrorReuseTest, StillFrameReusesTheMirrorAndEqualsAFreshOne) {
    const Scene scene = stillDemoScene();
    render::Renderer renderer({kSmall.cubeSize}, startingMap());
    const RgbImage first = renderFrame(renderer, scene, kSmall);
    EXPECT_FALSE(renderer.lastStats().mirrorReused);
    for (int frame = 1; frame < 3; ++frame) {
        const RgbImage again = renderFrame(renderer, scene, kSmall);
        EXPECT_TRUE(renderer.lastStats().mirrorReused) << "frame " << frame;
        EXPECT_EQ(differingBytes(again, first), 0u) << "frame " << frame;
    }
    EXPECT_EQ(differingBytes(first, freshFrame(scene, kSmall)), 0u);
}

struct Change {
    const char* name;
    std::function<void(Scene&, FrameRequest&)> apply;
};

void PrintTo(const Change& change, std::ostream* os) { *os << change.name; }

class MirrorReuseChange : public MirrorReuseTest, public ::testing::WithParamInterface<Change> {};

TEST_P(MirrorReuseChange, ShadesTheMirrorAgainAndMatchesAFreshFrame) {
    Scene scene = stillDemoScene();
    FrameRequest request = kSmall;
    render::Renderer renderer({request.cubeSize}, startingMap());
    const RgbImage before = renderFrame(renderer, scene, request);
    renderFrame(renderer, scene, request);
    ASSERT_TRUE(renderer.lastStats().mirrorReused);

    GetParam().apply(scene, request);
    const RgbImage after = renderFrame(renderer, scene, request);
    EXPECT_FALSE(renderer.lastStats().mirrorReused);
    EXPECT_GT(differingBytes(after, before), 0u) << "the change shows in the frame";
    EXPECT_EQ(differingBytes(after, freshFrame(scene, request)), 0u);
    // And once still again, the new mirror is the one kept.
    const RgbImage still = renderFrame(renderer, scene, request);
    EXPECT_TRUE(renderer.lastStats().mirrorReused);
    EXPECT_EQ(differingBytes(still, after), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    EachInput, MirrorReuseChange,
    ::testing::Values(
        Change{"CameraMovesTwoCentimetres", [](Scene& s, FrameRequest&) { s.camera.position.x += 0.02f; }},
        Change{"CameraTurns", [](Scene& s, FrameRequest&) { s.camera.target.x += 0.05f; }},
        Change{"BallMoves", [](Scene& s, FrameRequest&) { s.mirrors[0].center.x += 0.05f; }},
        Change{"BallDims", [](Scene& s, FrameRequest&) { s.mirrors[0].reflectance *= 0.5f; }},
        // Above and behind the camera: only the mirror sees it.
        Change{"ObjectOnlyTheMirrorSeesAppears",
               [](Scene& s, FrameRequest&) {
                   s.objects.push_back(unlitBox({0, 4.5f, 8}, glm::vec3(1.5f), {1, 0, 0}));
               }},
        // Lights shade what the mirror reflects, wherever they are.
        Change{"PointLightAppears",
               [](Scene& s, FrameRequest&) {
                   Light bulb;
                   bulb.type = LightType::Point;
                   bulb.position = {0, 3, 3};
                   bulb.intensity = 4;
                   s.lights.push_back(bulb);
               }},
        Change{"AmbientDims", [](Scene& s, FrameRequest&) { s.ambient *= 0.5f; }},
        Change{"CentreReflections", [](Scene&, FrameRequest& r) { r.reflections = ReflectionMode::Centre; }},
        Change{"NormalsView", [](Scene&, FrameRequest& r) { r.view = render::MirrorView::Normals; }},
        Change{"LargerCube", [](Scene&, FrameRequest& r) { r.cubeSize = 128; }},
        // The same aspect, so the view block is the same: only the size tells.
        Change{"LargerFrame",
               [](Scene&, FrameRequest& r) {
                   r.size = {320, 180};
               }}),
    [](const ::testing::TestParamInfo<Change>& info) { return std::string(info.param.name); });

// The normal map changes without the frame's inputs changing: the map's
// revision must say so, both for a new crater and for its undo.
TEST_F(MirrorReuseTest, CraterAndItsUndoShowInTheNextFrame) {
    const Scene scene = stillDemoScene();
    render::Renderer renderer({kSmall.cubeSize}, startingMap());
    render::SurfaceEdits edits(renderer);
    const RgbImage plain = renderFrame(renderer, scene, kSmall);
    renderFrame(renderer, scene, kSmall);

    const glm::vec3 towardsCamera = scene.camera.position - scene.mirrors[0].center;
    const auto hit =
        pickFromCentre(renderer.mirrorBvh(0), towardsCamera, render::Renderer::mirrorParams(scene.mirrors[0]).model);
    ASSERT_TRUE(hit);
    ASSERT_TRUE(edits.apply(edit::Press{0, craterAt(*hit, 0.3f, 0.1f, scene.mirrors[0].radius)}));
    const RgbImage dented = renderFrame(renderer, scene, kSmall);
    EXPECT_FALSE(renderer.lastStats().mirrorReused);
    EXPECT_GT(differingBytes(dented, plain), 0u) << "the crater shows";

    ASSERT_TRUE(edits.apply(edit::Undo{0}));
    const RgbImage undone = renderFrame(renderer, scene, kSmall);
    EXPECT_FALSE(renderer.lastStats().mirrorReused);
    EXPECT_EQ(differingBytes(undone, plain), 0u);
}

} // namespace
} // namespace dimple::test
