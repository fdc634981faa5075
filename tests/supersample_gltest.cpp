// Supersampling (render/supersampler.h) as a person sees it: edges ramp
// through every coverage level, a checker too fine to draw averages out,
// flat colours stay exact, and the mirror's kept pixels never stand in for
// another sample's.

#include "core/sample_pattern.h"
#include "gl/gl_fixture.h"
#include "render/supersampler.h"
#include "scene/normal_map_file.h"
#include "support/reference_tracer.h"
#include "support/scene_builders.h"

#include <cmath>
#include <map>
#include <set>

namespace dimple::test {
namespace {

constexpr glm::vec3 kWhite{1.0f}, kBlack{0.0f};

Scene constantSky(glm::vec3 color) {
    Scene scene;
    scene.sky = {color, color};
    return scene;
}

// Linear light of a pixel's red channel (the test scenes are grey).
double linearRed(const RgbImage& image, int x, int y) {
    return srgbToLinear(glm::vec3(float(image.at(x, y).r) / 255.0f)).r;
}

// A black box whose one visible edge is a vertical line, seen from a camera
// tilted up: the edge leans by about 0.05 pixel a row, so down the frame it
// crosses each pixel at every position.
Scene leaningEdge() {
    Scene scene = constantSky(kWhite);
    scene.camera = {{0.0f, 0.0f, 6.0f}, {0.0f, 3.0f, 0.0f}, 60.0f};
    // Tall and wide enough that no other edge is in the frame.
    scene.objects = {unlitBox({15.5f, 5.0f, 0.0f}, {30.0f, 30.0f, 1.0f}, kBlack)};
    return scene;
}

class EdgeRamp : public GlTest, public ::testing::WithParamInterface<int> {};

TEST_P(EdgeRamp, HasOneLevelPerSampleAndBoth) {
    const int n = GetParam();
    FrameRequest request;
    request.size = {640, 360};
    request.drawBall = false;
    request.samples = n;
    const RgbImage image = renderFrame(leaningEdge(), request);
    std::map<int, int> levels; // samples on the box -> pixels
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const double covered = 1.0 - linearRed(image, x, y);
            const int level = int(std::lround(covered * n));
            // Half an 8-bit step near white is 0.0045 of linear light.
            ASSERT_NEAR(covered, double(level) / n, 0.005) << "pixel " << x << "," << y << " lies between levels";
            ++levels[level];
        }
    ASSERT_EQ(int(levels.size()), n + 1);
    int partial = 0;
    for (int k = 1; k < n; ++k) partial += levels[k];
    // The edge drifts steadily across the pixels, so each level should get
    // its share of them; an axis-aligned grid's samples would pass the edge
    // together, leaving some levels with a tenth of theirs or less.
    for (int k = 1; k < n; ++k) EXPECT_GE(levels[k], partial / (n - 1) / 2) << "level " << k << " of " << n;
}

INSTANTIATE_TEST_SUITE_P(Samples, EdgeRamp, ::testing::Values(2, 4, 8, 16));

// A black and white checker of 5 cm cells on the ground, seen level from a
// metre up: rows just below the horizon cover hundreds of cells each.
TEST_F(GlTest, CheckerAtTheHorizonApproachesTheColoursAverage) {
    Scene scene = constantSky(kWhite);
    scene.camera = {{0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, -10.0f}, 60.0f};
    Object ground;
    ground.shape = Shape::Plane;
    ground.size = {4000.0f, 1.0f, 4000.0f};
    ground.color = kWhite;
    ground.checker = Checker{kBlack, 0.05f};
    ground.unlit = true;
    scene.objects = {ground};
    FrameRequest request;
    request.drawBall = false;
    // Rows 2 to 10 below the horizon (the middle row, the camera being level):
    // 15 to 80 metres away, where a pixel spans 2 to 10 cells across and more deep.
    const int top = request.size.y / 2 + 2, bottom = request.size.y / 2 + 10;
    double previous = 1.0;
    for (const int n : kSampleCounts) {
        request.samples = n;
        const RgbImage image = renderFrame(scene, request);
        double sum = 0.0, squares = 0.0;
        int pixels = 0;
        for (int y = top; y < bottom; ++y)
            for (int x = 0; x < image.width; ++x, ++pixels) {
                const double d = linearRed(image, x, y) - 0.5;
                sum += d;
                squares += d * d;
            }
        const double rms = std::sqrt(squares / pixels);
        std::printf("checker at the horizon, %2d samples: mean %+.3f, rms %.3f from the average\n", n, sum / pixels,
                    rms);
        EXPECT_LT(rms, previous) << n << " samples";
        previous = rms;
        if (n == 16) {
            // Sixteen independent samples would leave 0.125 (0.5 / sqrt 16);
            // neighbouring cells are not independent, hence the room.
            EXPECT_LT(rms, 0.2);
            // Averaged in sRGB codes instead of light, the mean would sit near
            // 0.21 - 0.5: half-covered pixels would look too dark.
            EXPECT_NEAR(sum / pixels, 0.0, 0.05);
        }
    }
}

// Unlit boxes of colours with no round 8-bit codes: wherever a pixel's
// 5x5 neighbourhood is one colour without supersampling, no sample of it
// can fall on anything else, and the average must give that colour back
// to the last bit.
TEST_F(GlTest, UnlitInteriorsStayExactlyTheirColour) {
    Scene scene = constantSky({0.31f, 0.52f, 0.77f});
    scene.objects = {unlitBox({-1.5f, 1.0f, 0.0f}, {1.0f, 1.5f, 1.0f}, {0.93f, 0.21f, 0.07f}),
                     unlitBox({1.5f, 0.7f, -1.0f}, {1.2f, 1.0f, 1.2f}, {0.11f, 0.63f, 0.42f}),
                     unlitSphere({0.0f, 2.2f, -2.0f}, 0.6f, {0.57f, 0.57f, 0.13f})};
    FrameRequest request;
    request.drawBall = false;
    const RgbImage plain = renderFrame(scene, request);
    for (const int n : {4, 16}) {
        request.samples = n;
        const RgbImage smooth = renderFrame(scene, request);
        int interior = 0, changed = 0;
        for (int y = 2; y < plain.height - 2; ++y)
            for (int x = 2; x < plain.width - 2; ++x) {
                bool flat = true;
                for (int dy = -2; dy <= 2 && flat; ++dy)
                    for (int dx = -2; dx <= 2 && flat; ++dx) flat = plain.at(x + dx, y + dy) == plain.at(x, y);
                if (!flat) continue;
                ++interior;
                changed += smooth.at(x, y) != plain.at(x, y);
            }
        EXPECT_GT(interior, plain.width * plain.height / 2);
        EXPECT_EQ(changed, 0) << n << " samples";
    }
}

RgbImage renderJittered(render::Renderer& renderer, const Scene& scene, glm::vec2 jitterPx) {
    const glm::ivec2 size{320, 180};
    render::OffscreenTarget target(size.x, size.y);
    render::FrameContext frame{scene, 0.0, sceneCamera(scene), size};
    frame.jitterPx = jitterPx;
    renderer.render(frame, target.target());
    return readImage(target.target());
}

// Mirror reuse puts back the last frame's mirror when its inputs are the
// same; a sample shifted elsewhere in the pixel must be shaded afresh, and
// a frame that is not shifted must not take a shifted one's pixels either.
TEST_F(GlTest, SamplesNeverReuseAnotherSamplesMirror) {
    const Scene scene = stillDemoScene();
    const glm::vec2 a{0.375f, -0.125f}, b{-0.375f, 0.125f}, centre{0.0f};
    render::Renderer fresh(512, flatNormalMap(64, 32));
    const RgbImage expectedB = renderJittered(fresh, scene, b);
    const RgbImage expectedCentre = renderJittered(fresh, scene, centre);

    render::Renderer renderer(512, flatNormalMap(64, 32));
    renderJittered(renderer, scene, a);
    EXPECT_EQ(differingBytes(renderJittered(renderer, scene, b), expectedB), 0u);
    EXPECT_FALSE(renderer.lastStats().mirrorReused);
    EXPECT_EQ(differingBytes(renderJittered(renderer, scene, centre), expectedCentre), 0u);
    EXPECT_FALSE(renderer.lastStats().mirrorReused);
    // Unshifted frames still reuse each other's, as before.
    renderJittered(renderer, scene, centre);
    EXPECT_TRUE(renderer.lastStats().mirrorReused);
}

} // namespace
} // namespace dimple::test
