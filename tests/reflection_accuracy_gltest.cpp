// Does the mirror show what a real mirror would? Each scene is rendered in
// both reflection modes and traced exactly on the CPU; inside the ball, the
// share of pixels showing the same scene colour as the reference is the
// figure. The README's table comes from this test's output:
//   DIMPLE_PRINT_ACCURACY=1 dimple_gltests --gtest_filter='*ReflectionAccuracy*' | grep '^|'
// and its picture from DIMPLE_ACCURACY_IMAGES=DIR (reference | corrected | centre).

#include "gl/gl_fixture.h"
#include "scene/normal_map_file.h"
#include "support/accuracy_scenes.h"
#include "support/reference_tracer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace dimple::test {
namespace {

// The measuring conditions: 640x360 and the default cube size,
// auto, which follows the mirror's size on screen.
constexpr int kWidth = 640, kHeight = 360, kCubeSize = 0;
// Silhouettes: GPU (single precision) and tracer (double) may disagree on
// which side of an edge a pixel centre falls.
constexpr int kSilhouetteBand = 2;
// Fewer ball pixels than this would make one pixel worth more than 0.05%.
constexpr int kMinBallPixels = 2000;

// The accuracy issue's own targets (issue 4), not figures from a run.
constexpr double kCorrectedMin = 0.97;
constexpr double kOutsideMin = 0.98;
// Where near objects matter, the centre approximation is expected to be far
// worse; this margin only says "clearly worse", not how much.
constexpr double kCentreDeficit = 0.03;
// Where nothing is near, the corrected lookup may lose this much to the
// centre's: its distances snap far silhouettes to their texels, which moves
// some edge pixels to the other side.
constexpr double kFarLoss = 0.003;

// Each scene's corrected share at 3ad53f5, before issue #16 made the mirror
// pass cheaper (DIMPLE_PRINT_ACCURACY's figures, to four places). #16 allows
// a cheaper search to lose at most kSpeedLoss of it in any scene. These are
// the state the issue measures against, not figures to refresh as the code
// changes. A scene added since has only the targets above.
constexpr double kSpeedLoss = 0.003;
const std::map<std::string, double> kBeforeSpeedWork = {
    {"near_boxes", 0.9737},    {"spheres_around", 0.9768}, {"above_below", 0.9771}, {"room", 0.9849},
    {"grazing_close", 0.9762}, {"grazing_low", 0.9789},    {"far_objects", 0.9952}, {"gltf_models", 0.9708},
};

const char* envOrNull(const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? v : nullptr;
}

RgbImage render(render::Renderer& renderer, const Scene& scene, ReflectionMode mode) {
    FrameRequest request;
    request.size = {kWidth, kHeight};
    request.cubeSize = kCubeSize;
    request.reflections = mode;
    return renderFrame(renderer, scene, request);
}

// No scene here has black in it: a black ball pixel is a hole the lookup
// left (or a NaN, which the present pass turns into black).
int blackPixels(const RgbImage& image, const std::vector<std::uint8_t>& mask) {
    int count = 0;
    for (std::size_t i = 0; i < mask.size(); ++i)
        if (mask[i] && image.rgb[3 * i] == 0 && image.rgb[3 * i + 1] == 0 && image.rgb[3 * i + 2] == 0) ++count;
    return count;
}

// Mismatching ball pixels painted white, matching ones darkened: where a
// mode goes wrong, at a glance.
RgbImage misses(const RgbImage& image, const RgbImage& reference, const std::vector<std::uint8_t>& compared,
                const std::vector<glm::u8vec3>& palette) {
    RgbImage out = image;
    for (std::size_t i = 0; i < compared.size(); ++i) {
        if (!compared[i]) continue;
        const int x = int(i) % image.width, y = int(i) / image.width;
        const bool miss =
            nearestPaletteIndex(image.at(x, y), palette) != nearestPaletteIndex(reference.at(x, y), palette);
        for (std::size_t c = 0; c < 3; ++c) out.rgb[3 * i + c] = miss ? 255 : std::uint8_t(out.rgb[3 * i + c] / 3);
    }
    return out;
}

// The ball's bounding box with a margin, clamped to the frame.
struct Box {
    int x0, y0, x1, y1; // x1, y1 exclusive
};

Box around(const std::vector<std::uint8_t>& mask, int width, int height) {
    constexpr int kMargin = 16;
    Box b{width, height, 0, 0};
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        const int x = int(i) % width, y = int(i) / width;
        b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x + 1), std::max(b.y1, y + 1)};
    }
    return {std::max(b.x0 - kMargin, 0), std::max(b.y0 - kMargin, 0), std::min(b.x1 + kMargin, width),
            std::min(b.y1 + kMargin, height)};
}

// The box, each pixel doubled, so the pictures show single pixels.
RgbImage zoomed(const RgbImage& image, Box b) {
    RgbImage out;
    out.width = 2 * (b.x1 - b.x0);
    out.height = 2 * (b.y1 - b.y0);
    out.rgb.resize(std::size_t(out.width) * std::size_t(out.height) * 3);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 3; ++c)
                out.rgb[(std::size_t(y) * out.width + x) * 3 + c] = image.at(b.x0 + x / 2, b.y0 + y / 2)[c];
    return out;
}

// Images left to right with a white gutter between them.
RgbImage sideBySide(const std::vector<RgbImage>& images) {
    constexpr int kGutter = 6;
    RgbImage out;
    out.height = images.front().height;
    out.width = int(images.size()) * (images.front().width + kGutter) - kGutter;
    out.rgb.assign(std::size_t(out.width) * std::size_t(out.height) * 3, 255);
    for (std::size_t k = 0; k < images.size(); ++k) {
        const RgbImage& im = images[k];
        const int x0 = int(k) * (im.width + kGutter);
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x)
                for (int c = 0; c < 3; ++c)
                    out.rgb[(std::size_t(y) * out.width + x0 + x) * 3 + c] =
                        im.rgb[(std::size_t(y) * im.width + x) * 3 + c];
    }
    return out;
}

struct Figures {
    MatchStats corrected, centre, outside;
};

// One line per scene for a person, a markdown row for the README, and
// the pictures, when asked for.
void report(const AccuracyScene& c, const Figures& f, const ReferenceFrame& ref, const RgbImage& corrected,
            const RgbImage& centre, const std::vector<glm::u8vec3>& palette) {
    std::printf("accuracy %-15s corrected %.4f  centre %.4f  outside %.4f  (%d ball pixels)\n", c.name.c_str(),
                f.corrected.share(), f.centre.share(), f.outside.share(), f.corrected.pixels);
    if (envOrNull("DIMPLE_PRINT_ACCURACY"))
        std::printf("| %s | %.3f | %.3f | %.3f | %d |\n", c.name.c_str(), f.corrected.share(), f.centre.share(),
                    f.outside.share(), f.corrected.pixels);
    if (const char* dir = envOrNull("DIMPLE_ACCURACY_IMAGES")) {
        const std::string base = std::string(dir) + "/reflections-" + c.name;
        const Box b = around(ref.ballMask, kWidth, kHeight);
        writeDebugImage(base + ".png", sideBySide({zoomed(ref.image, b), zoomed(corrected, b), zoomed(centre, b)}));
        const auto compared = erode(ref.ballMask, kWidth, kHeight, kSilhouetteBand);
        writeDebugImage(base + "-misses.png", sideBySide({zoomed(misses(corrected, ref.image, compared, palette), b),
                                                          zoomed(misses(centre, ref.image, compared, palette), b)}));
    }
}

class ReflectionAccuracy : public GlTest, public ::testing::WithParamInterface<AccuracyScene> {
public:
    static void SetUpTestSuite() {
        GlTest::SetUpTestSuite();
        if (envOrNull("DIMPLE_PRINT_ACCURACY"))
            std::printf("| Scene | Corrected | Centre | Outside the ball | Ball pixels |\n|---|---|---|---|---|\n");
    }
};

TEST_P(ReflectionAccuracy, CorrectedMatchesTheTracer) {
    const AccuracyScene& c = GetParam();
    const ReferenceFrame ref = traceReference(c.scene, kWidth, kHeight, 0.0);
    render::Renderer renderer({kCubeSize}, flatNormalMap(64, 32));
    const RgbImage corrected = render(renderer, c.scene, ReflectionMode::Corrected);
    const RgbImage centre = render(renderer, c.scene, ReflectionMode::Centre);

    const auto palette = scenePalette(c.scene);
    const Figures f{snappedMatch(corrected, ref.image, ref.ballMask, palette, kSilhouetteBand),
                    snappedMatch(centre, ref.image, ref.ballMask, palette, kSilhouetteBand),
                    snappedMatch(corrected, ref.image, invert(ref.ballMask), palette, kSilhouetteBand)};
    report(c, f, ref, corrected, centre, palette);
    RecordProperty("corrected", std::to_string(f.corrected.share()));
    RecordProperty("centre", std::to_string(f.centre.share()));

    ASSERT_GE(f.corrected.pixels, kMinBallPixels) << "the ball must fill a fair part of the frame";
    EXPECT_GE(f.outside.share(), kOutsideMin) << "the scene or camera conventions disagree with the tracer";
    EXPECT_GE(f.corrected.share(), kCorrectedMin);
    if (const auto before = kBeforeSpeedWork.find(c.name); before != kBeforeSpeedWork.end()) {
        EXPECT_GE(f.corrected.share(), before->second - kSpeedLoss) << "lost to the speed work (#16)";
    }
    EXPECT_EQ(blackPixels(corrected, ref.ballMask), 0);
    if (c.nearObjectsMatter) {
        EXPECT_LT(f.centre.share(), f.corrected.share() - kCentreDeficit)
            << "near objects should make the centre approximation clearly wrong";
    } else {
        EXPECT_GE(f.corrected.share(), f.centre.share() - kFarLoss);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReflectionAccuracy, ::testing::ValuesIn(accuracyScenes()),
                         [](const auto& info) { return info.param.name; });

} // namespace
} // namespace dimple::test
