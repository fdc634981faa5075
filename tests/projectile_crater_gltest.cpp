// Shots and the normal map, as `dimple render --shoot-at` puts them
// together: what lands dents the map where it landed, what misses leaves the
// map alone, the frame rate changes no texel, and a thousand in flight draw
// without errors and without more draw calls.

#include "gl/gl_fixture.h"
#include "render/crater_stamp.h"
#include "render/offscreen_target.h"
#include "sim/projectiles.h"

#include <cstring>
#include <random>

namespace dimple::test {
namespace {

// The renderer's mirror, map and a stamp, with shots stepped at a frame rate.
struct Range {
    render::Renderer renderer{{16}, flatNormalMap(512, 256)};
    render::CraterStamp stamp{renderer.mirrorBvh(0)};

    std::vector<Impact> run(Projectiles& sim, const Scene& scene, double untilS, double frameS) {
        const std::vector<MirrorBody> mirror = renderer.mirrorBodies(scene);
        std::vector<Impact> impacts;
        for (double t = 0.0; t < untilS + 0.5 * frameS; t += frameS) {
            const std::size_t before = impacts.size();
            sim.advanceTo(t, scene, mirror, impacts);
            for (std::size_t i = before; i < impacts.size(); ++i)
                stamp.press(renderer.normalMap(0), craterFromImpact(impacts[i], {}));
        }
        return impacts;
    }
    NormalMapImage map() { return renderer.normalMap(0).download(); }
};

bool sameBits(const NormalMapImage& a, const NormalMapImage& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(glm::vec4)) == 0;
}

ProjectileSettings settings(float gravity) {
    ProjectileSettings s;
    s.gravity = gravity;
    return s;
}

class ProjectileCrater : public GlTest {};

TEST_F(ProjectileCrater, AMissLeavesTheMapBitIdentical) {
    Range range;
    const Scene scene = demoScene();
    const NormalMapImage before = range.map();
    Projectiles sim(settings(9.81f));
    const glm::vec3 eye = scene.camera.position;
    for (glm::vec3 at : {glm::vec3(1.4f, 1.3f, 0.0f), glm::vec3(-1.3f, 2.0f, 0.0f), glm::vec3(0.0f, 0.0f, 3.0f)})
        sim.fire({eye, at - eye}, 0.0);
    EXPECT_TRUE(range.run(sim, scene, 2.0, 1.0 / 60.0).empty());
    EXPECT_TRUE(sameBits(before, range.map()));
}

struct AimCase {
    const char* name;
    glm::vec3 direction; // from the ball's centre to the aimed point
};

class ProjectileCraterAt : public GlTest, public ::testing::WithParamInterface<AimCase> {};

// The deepest texel is the crater's middle; it must be the texel under the
// aimed point, as the mesh's own UVs place it.
TEST_P(ProjectileCraterAt, DeepestWhereTheShotWasAimed) {
    Range range;
    Scene scene;
    scene.objects.clear();
    const glm::vec3 unit = glm::normalize(GetParam().direction);
    const glm::vec3 target = scene.mirrors[0].center + scene.mirrors[0].radius * unit;
    Projectiles sim(settings(0.0f));
    const glm::vec3 from = target + 5.0f * unit;
    sim.fire({from, target - from}, 0.0);
    ASSERT_EQ(range.run(sim, scene, 1.0, 1.0 / 60.0).size(), 1u);

    const auto hit = range.renderer.mirrorBvh(0).firstHit({2.0f * unit, -unit});
    ASSERT_TRUE(hit);
    const NormalMapImage map = range.map();
    std::size_t deepest = 0;
    for (std::size_t i = 0; i < map.texels.size(); ++i)
        if (map.texels[i].a < map.texels[deepest].a) deepest = i;
    ASSERT_LT(map.texels[deepest].a, 0.0f);
    const glm::vec2 got(float(deepest % std::size_t(map.width)) + 0.5f, float(deepest / std::size_t(map.width)) + 0.5f);
    const glm::vec2 want = hit->uv * glm::vec2(map.width, map.height);
    glm::vec2 gap = glm::abs(got - want);
    gap.x = std::min(gap.x, float(map.width) - gap.x); // u wraps at the seam
    // The bowl's bottom is flat to within rounding over a texel or two.
    EXPECT_LE(std::max(gap.x, gap.y), 2.0f) << "deepest texel " << got.x << "," << got.y;
}

INSTANTIATE_TEST_SUITE_P(Aims, ProjectileCraterAt,
                         ::testing::Values(AimCase{"front", {0, 0, 1}}, AimCase{"upper_left", {-0.5f, 0.6f, 0.6f}},
                                           AimCase{"near_the_pole", {0.1f, 1.0f, 0.05f}},
                                           AimCase{"on_the_seam", {0.0f, -0.2f, -1.0f}}),
                         [](const auto& info) { return std::string(info.param.name); });

void fireVolley(Projectiles& sim, const Scene& scene) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> spread(-1.2f, 1.2f);
    for (int i = 0; i < 24; ++i) {
        const glm::vec3 at = scene.mirrors[0].center + glm::vec3(spread(rng), spread(rng) + 0.4f, 0.0f);
        sim.fire({scene.camera.position, at - scene.camera.position}, 0.021 * i);
    }
}

TEST_F(ProjectileCrater, FrameRateChangesNoTexel) {
    const Scene scene = demoScene();
    NormalMapImage maps[2];
    const double frames[2] = {1.0 / 30.0, 1.0 / 300.0};
    for (int r = 0; r < 2; ++r) {
        Range range;
        Projectiles sim(settings(9.81f));
        fireVolley(sim, scene);
        EXPECT_GT(range.run(sim, scene, 2.0, frames[r]).size(), 5u);
        maps[r] = range.map();
    }
    EXPECT_FALSE(sameBits(maps[0], flatNormalMap(512, 256)));
    EXPECT_TRUE(sameBits(maps[0], maps[1]));
}

TEST_F(ProjectileCrater, AThousandInFlightDrawWithoutMoreDrawCalls) {
    const Scene scene = demoScene();
    Projectiles sim(settings(9.81f));
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> spread(-0.25f, 0.25f);
    const render::CameraPose camera = sceneCamera(scene);
    for (int i = 0; i < 1000; ++i)
        sim.fire({camera.position, glm::normalize(camera.forward) + glm::vec3(spread(rng), spread(rng) + 0.2f, 0.0f)},
                 0.0);
    Range range;
    const std::vector<Impact> impacts = range.run(sim, scene, 0.2, 1.0 / 60.0);
    std::vector<Object> shots;
    sim.appendObjects(scene, 0.2, shots);
    ASSERT_GT(shots.size(), 900u);

    int drawCalls[2] = {};
    std::size_t changed = 0;
    std::vector<std::uint8_t> pixels[2];
    for (int withShots = 0; withShots < 2; ++withShots) {
        render::Renderer renderer({64}, flatNormalMap(64, 32)); // fresh, so both capture all six faces
        render::OffscreenTarget target(320, 180);
        const render::FrameContext frame{scene,
                                         0.2,
                                         camera,
                                         {320, 180},
                                         render::MirrorView::Shaded,
                                         ReflectionMode::Corrected,
                                         true,
                                         withShots ? std::span<const Object>(shots) : std::span<const Object>()};
        renderer.render(frame, target.target());
        drawCalls[withShots] = renderer.lastStats().drawCalls;
        pixels[withShots] = render::readPixels(target.target());
    }
    for (std::size_t i = 0; i < pixels[0].size(); ++i) changed += pixels[0][i] != pixels[1][i];
    EXPECT_GT(changed, 500u) << "the projectiles are visible";
    // Instanced: at most one more draw (their shape's batch) per view, main and six faces.
    EXPECT_LE(drawCalls[1], drawCalls[0] + 7);
    EXPECT_EQ(impacts.size() + sim.liveCount(), 1000u);
}

} // namespace
} // namespace dimple::test
