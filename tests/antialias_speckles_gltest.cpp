// The mirror aliases most: isolated pixels of a reflected object's colour
// beside its reflection (issue #21's speckles, countSpeckles). Supersampled
// as `render` is by default (--samples 4), the mirror may show no more of
// them than the exact trace of the same pixels, without anti-aliasing,
// twice over plus 0.02% of the mirror's pixels: the bound.
// DIMPLE_SPECKLE_IMAGES=DIR writes each case's frames (1 sample, 4, the trace) there.

#include "app/settings.h"
#include "cli/command_line.h"
#include "gl/gl_fixture.h"
#include "scene/normal_map_file.h"
#include "scene/scene_json.h"
#include "support/accuracy_scenes.h"
#include "support/reference_tracer.h"

#include <cstdio>
#include <cstdlib>

namespace dimple::test {
namespace {

// The measuring conditions: 640x360, the default (auto) cube size.
constexpr int kWidth = 640, kHeight = 360;
constexpr int kThreshold = 48; // of 255, in some channel
constexpr int kSamples = 4;
static_assert(cli::kRenderSamples == kSamples, "the bound is render's default's");

struct Case {
    AccuracyScene scene;
    ReflectionMode mode;
};

class AntiAliasedSpeckles : public GlTest, public ::testing::WithParamInterface<Case> {};

TEST_P(AntiAliasedSpeckles, AntiAliasedFallToTheBound) {
    const Case& c = GetParam();
    const ReferenceFrame ref = traceReference(c.scene.scene, kWidth, kHeight, 0.0);
    render::Renderer renderer({0}, flatNormalMap(64, 32));
    FrameRequest request;
    request.size = {kWidth, kHeight};
    request.cubeSize = 0;
    request.reflections = c.mode;
    const RgbImage one = renderFrame(renderer, c.scene.scene, request);
    const int aliased = countSpeckles(one, ref.ballMask, kThreshold);
    request.samples = kSamples;
    const RgbImage four = renderFrame(renderer, c.scene.scene, request);
    const int smooth = countSpeckles(four, ref.ballMask, kThreshold);
    if (const char* dir = std::getenv("DIMPLE_SPECKLE_IMAGES")) {
        const std::string base = std::string(dir) + "/" + c.scene.name + "-" + reflectionModeName(c.mode);
        writeDebugImage(base + "-1.png", one);
        writeDebugImage(base + "-4.png", four);
        writeDebugImage(base + "-ref.png", ref.image);
    }
    const int exact = countSpeckles(ref.image, ref.ballMask, kThreshold);
    int mirrorPixels = 0;
    for (const std::uint8_t m : ref.ballMask) mirrorPixels += m;
    const double bound = 2.0 * exact + 0.0002 * mirrorPixels;
    std::printf("speckles %-15s %-9s exact %3d, 1 sample %3d, %d samples %3d (bound %.1f of %d mirror pixels)\n",
                c.scene.name.c_str(), reflectionModeName(c.mode), exact, aliased, kSamples, smooth, bound,
                mirrorPixels);
    EXPECT_LE(smooth, bound);
}

// The window draws through the same Supersampler: its default is held to the bound too.
TEST(AntiAliasedSpecklesDefaults, TheWindowStartsWithTheSamplesTheBoundIsFor) {
    EXPECT_EQ(app::StoredSettings{}.samples, kSamples);
}

std::vector<Case> cases() {
    std::vector<Case> all;
    for (const AccuracyScene& s : accuracyScenes())
        for (const ReflectionMode mode : {ReflectionMode::Corrected, ReflectionMode::Centre}) all.push_back({s, mode});
    return all;
}

INSTANTIATE_TEST_SUITE_P(Scenes, AntiAliasedSpeckles, ::testing::ValuesIn(cases()), [](const auto& info) {
    return info.param.scene.name + "_" + reflectionModeName(info.param.mode);
});

} // namespace
} // namespace dimple::test
