// Craters as a person sees them in `--view normals`: the same crater, seen
// head-on, looks the same on the equator, at either pole and across the
// texture's seam (no stretching, no crack). And the shading around them: a
// flat map is the plain ball, and the grey tint is there only when asked.

#include "app/surface_editor.h"
#include "gl/gl_fixture.h"
#include "support/named_direction.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace dimple::test {
namespace {

constexpr int kSize = 160;
constexpr float kCraterRadius = 0.4f;

Scene headOnScene(glm::vec3 direction) {
    Scene scene;
    scene.sky.top = scene.sky.bottom = {0.5f, 0.5f, 0.5f};
    scene.objects.clear();
    scene.mirrors[0].center = {0, 1, 0};
    scene.mirrors[0].radius = 1.0f;
    scene.camera.position = scene.mirrors[0].center + glm::normalize(direction) * 3.5f;
    scene.camera.target = scene.mirrors[0].center;
    scene.camera.fovYDeg = 30.0f;
    return scene;
}

FrameRequest normalsView() {
    FrameRequest r;
    r.size = {kSize, kSize};
    r.view = render::MirrorView::Normals;
    r.cubeSize = 16;
    return r;
}

RgbImage renderHeadOn(glm::vec3 direction, bool crater) {
    const Scene scene = headOnScene(direction);
    render::Renderer renderer({16}, flatNormalMap(1024, 512));
    if (crater) {
        render::SurfaceEdits edits(renderer, render::History::None);
        const Status pressed = app::pressCraters(edits, renderer, scene, {direction}, {kCraterRadius, 0.06f});
        EXPECT_TRUE(pressed) << pressed.error().message;
    }
    return renderFrame(renderer, scene, normalsView());
}

// The view-space normal a pixel of the normals view shows, split into its
// lean away from the image centre (radial) and around it (tangential).
struct Lean {
    float radius; // pixels from the image centre
    float radial, tangential;
};

Lean leanAt(const RgbImage& image, int x, int y) {
    const glm::vec3 n = glm::vec3(image.at(x, y)) / 255.0f * 2.0f - 1.0f;
    const glm::vec2 offset{float(x) + 0.5f - 0.5f * kSize, 0.5f * kSize - (float(y) + 0.5f)};
    const float r = glm::length(offset);
    const glm::vec2 out = offset / r;
    return {r, n.x * out.x + n.y * out.y, n.y * out.x - n.x * out.y};
}

// Mean radial lean in one-pixel rings around the centre.
std::vector<float> radialProfile(const RgbImage& image) {
    std::vector<float> sum(kSize / 2, 0.0f), count(kSize / 2, 0.0f);
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Lean l = leanAt(image, x, y);
            const auto ring = std::size_t(l.radius);
            if (ring >= sum.size()) continue;
            sum[ring] += l.radial, count[ring] += 1.0f;
        }
    }
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] /= std::max(count[i], 1.0f);
    return sum;
}

class CraterHeadOn : public GlTest, public ::testing::WithParamInterface<NamedDirection> {};

TEST_P(CraterHeadOn, LooksLikeTheSameCraterOnTheEquator) {
    static const RgbImage equator = renderHeadOn({1, 0, 0.3f}, true);
    static const std::vector<float> reference = radialProfile(equator);
    static const std::vector<float> plain = radialProfile(renderHeadOn({1, 0, 0.3f}, false));
    const RgbImage image = renderHeadOn(GetParam().direction, true);
    const std::vector<float> profile = radialProfile(image);

    // The crater shows: its lean differs from the plain ball's by far more
    // than the tolerances below.
    float visible = 0.0f;
    for (std::size_t i = 0; i < profile.size(); ++i) visible = std::max(visible, std::abs(reference[i] - plain[i]));
    EXPECT_GT(visible, 0.25f);

    // Ring by ring the same bowl and rim. Ring means average away the 8-bit
    // steps (2/255 = 0.008 per component); what is left is the polygon,
    // whose facets lie differently at the poles than on the equator.
    for (std::size_t i = 2; i < profile.size(); ++i)
        EXPECT_NEAR(profile[i], reference[i], 0.02f) << "ring " << i << " px";

    // Pixel by pixel round: no pixel leans around the centre, or away from
    // it unlike its ring, by more than 8-bit steps and facets allow. A crack
    // (texels the stamp missed) would lean like the plain ball, 0.1 to 0.4 off.
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Lean l = leanAt(image, x, y);
            if (l.radius < 3.0f || std::size_t(l.radius) >= profile.size()) continue;
            EXPECT_LT(std::abs(l.tangential), 0.05f) << x << "," << y;
            EXPECT_NEAR(l.radial, reference[std::size_t(l.radius)], 0.05f) << x << "," << y;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Places, CraterHeadOn,
                         ::testing::Values(NamedDirection{"equator_front", {0, 0, 1}},
                                           NamedDirection{"north_pole", {0, 1, 0}},
                                           NamedDirection{"south_pole", {0, -1, 0}}, NamedDirection{"seam", {0, 0, -1}},
                                           NamedDirection{"seam_near_the_north_pole", {0, 0.8f, -0.6f}},
                                           NamedDirection{"beside_the_south_pole", {0.15f, -1, 0.1f}}),
                         [](const auto& info) { return std::string(info.param.name); });

class MirrorShading : public GlTest {};

TEST_F(MirrorShading, FlatMapShowsTheGeometricNormals) {
    const Scene scene = headOnScene({0.3f, 0.4f, 1.0f});
    const RgbImage image = renderFrame(scene, normalsView());
    const glm::mat4 view =
        glm::lookAt(scene.camera.position, scene.camera.target, upFor(scene.camera.target - scene.camera.position));
    const glm::mat4 proj = glm::perspective(glm::radians(scene.camera.fovYDeg), 1.0f, 0.1f, 100.0f);
    const glm::mat4 toWorld = glm::inverse(proj * view);
    int compared = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const glm::vec2 ndc{(float(x) + 0.5f) / kSize * 2.0f - 1.0f, 1.0f - (float(y) + 0.5f) / kSize * 2.0f};
            const glm::vec4 far = toWorld * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - scene.camera.position);
            // Ray against the analytic sphere.
            const glm::vec3 oc = scene.camera.position - scene.mirrors[0].center;
            const float b = glm::dot(oc, dir), c = glm::dot(oc, oc) - 1.0f;
            if (b * b - c < 0.0f) continue;
            const glm::vec3 n = glm::normalize(oc + (-b - std::sqrt(b * b - c)) * dir);
            const glm::vec3 expected = glm::mat3(view) * n;
            // Near the silhouette a pixel straddles the polygon's edge.
            if (expected.z < 0.3f) continue;
            const glm::vec3 shown = glm::vec3(image.at(x, y)) / 255.0f * 2.0f - 1.0f;
            // Two 8-bit steps and the polygon's interpolated normals.
            ASSERT_NEAR(glm::distance(shown, expected), 0.0f, 0.02f) << x << "," << y;
            ++compared;
        }
    }
    EXPECT_GT(compared, kSize * kSize / 2);
}

// A mirror in a red world reflects red whichever way its normals point, so
// any other colour on it is the grey tint.
int nonRedPixels(float tint, bool crater) {
    Scene scene = headOnScene({0, 0.2f, 1});
    scene.sky.top = scene.sky.bottom = {1, 0, 0};
    scene.mirrors[0].tint = tint;
    render::Renderer renderer({16}, flatNormalMap(512, 256));
    if (crater) {
        render::SurfaceEdits edits(renderer, render::History::None);
        EXPECT_TRUE(app::pressCraters(edits, renderer, scene, {{0, 0.2f, 1}}, {kCraterRadius, 0.06f}));
    }
    FrameRequest request = normalsView();
    request.view = render::MirrorView::Shaded;
    const RgbImage image = renderFrame(renderer, scene, request);
    int count = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) count += image.at(x, y) != glm::u8vec3(255, 0, 0);
    return count;
}

TEST_F(MirrorShading, FlatMapIsNeverGreyed) { EXPECT_EQ(nonRedPixels(1.0f, false), 0); }

TEST_F(MirrorShading, CraterIsGreyedByDefault) { EXPECT_GT(nonRedPixels(1.0f, true), 500); }

TEST_F(MirrorShading, TintZeroTurnsTheGreyOff) { EXPECT_EQ(nonRedPixels(0.0f, true), 0); }

} // namespace
} // namespace dimple::test
