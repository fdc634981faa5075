// The reference tracer is what GPU frames are judged by, so it is checked
// here against glm's own camera matrices and hand-worked expectations.

#include "support/image_compare.h"
#include "support/reference_tracer.h"
#include "support/scene_builders.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace dimple::test {
namespace {

const glm::vec3 kSkyColor{0.3f, 0.6f, 0.9f};

glm::u8vec3 bytes(glm::vec3 srgb) { return glm::u8vec3(glm::round(255.0f * glm::clamp(srgb, 0.0f, 1.0f))); }

// Nothing but a constant sky, the ball out of the way.
Scene emptyScene(glm::vec3 cameraPos, glm::vec3 target) {
    Scene scene;
    scene.camera.position = cameraPos;
    scene.camera.target = target;
    scene.sky = {kSkyColor, kSkyColor};
    scene.mirrors[0].center = {0.0f, -100.0f, 0.0f};
    return scene;
}

// Independent of the tracer: glm's matrices, then the viewport with y = 0 at the top.
glm::ivec2 projectToPixel(const Camera& camera, glm::vec3 world, int width, int height,
                          glm::vec3 up = {0.0f, 1.0f, 0.0f}) {
    const glm::mat4 view = glm::lookAt(camera.position, camera.target, up);
    const glm::mat4 proj =
        glm::perspective(glm::radians(camera.fovYDeg), static_cast<float>(width) / height, 0.1f, 100.0f);
    const glm::vec4 clip = proj * view * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>(std::floor((ndc.x + 1.0f) * 0.5f * width)),
            static_cast<int>(std::floor((1.0f - ndc.y) * 0.5f * height))};
}

// Name a data-table row in failure messages rather than dumping its bytes.
template <typename Case>
requires requires(const Case& c) { std::string(c.name); }
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

int idAt(const ReferenceFrame& frame, glm::ivec2 p) { return frame.objectId[p.y * frame.image.width + p.x]; }
bool ballAt(const ReferenceFrame& frame, glm::ivec2 p) { return frame.ballMask[p.y * frame.image.width + p.x]; }

TEST(ReferenceTracerSrgb, MatchesTheStandardCurve) {
    EXPECT_EQ(srgbToLinear(glm::vec3(0.0f)), glm::vec3(0.0f));
    EXPECT_EQ(srgbToLinear(glm::vec3(1.0f)).x, 1.0f);
    EXPECT_NEAR(srgbToLinear(glm::vec3(0.5f)).x, 0.2140411f, 1e-6f);
    EXPECT_NEAR(srgbToLinear(glm::vec3(0.04045f)).x, 0.04045f / 12.92f, 1e-7f); // the linear toe
    EXPECT_NEAR(linearToSrgb(glm::vec3(0.2140411f)).x, 0.5f, 1e-6f);
    for (float c = 0.0f; c <= 1.0f; c += 1.0f / 64.0f)
        EXPECT_NEAR(linearToSrgb(srgbToLinear(glm::vec3(c))).x, c, 1e-6f);
}

struct UnlitBoxCase {
    const char* name;
    glm::vec3 cameraPos, target;
    float fovYDeg;
    int width, height;
    glm::vec3 boxCenter, boxSize;
};

const UnlitBoxCase kUnlitBoxCases[] = {
    {"HeadOn", {0, 1, 6}, {0, 1, 0}, 60, 320, 180, {0.8f, 1.2f, 0}, {0.5f, 0.5f, 0.5f}},
    {"Oblique", {4, 3, 5}, {0, 0.5f, 0}, 50, 320, 240, {-1, 0.5f, 0.5f}, {0.6f, 1.0f, 0.4f}},
    {"WideNarrowFov", {0, 2, 8}, {0, 1, 0}, 30, 400, 100, {1.8f, 1.1f, -1}, {0.4f, 0.4f, 0.4f}},
    {"Tall", {-3, 1, 3}, {0, 1, 0}, 75, 120, 300, {0.3f, 2.2f, -0.4f}, {0.5f, 0.5f, 0.5f}},
};

class ReferenceTracerUnlitBox : public testing::TestWithParam<UnlitBoxCase> {};

TEST_P(ReferenceTracerUnlitBox, ExactColourAtProjectedCentre) {
    const UnlitBoxCase& c = GetParam();
    Scene scene = emptyScene(c.cameraPos, c.target);
    scene.camera.fovYDeg = c.fovYDeg;
    const glm::vec3 color{0.9f, 0.2f, 0.35f};
    scene.objects.push_back(unlitBox(c.boxCenter, c.boxSize, color));

    const ReferenceFrame frame = traceReference(scene, c.width, c.height, 0.0);
    const glm::ivec2 p = projectToPixel(scene.camera, c.boxCenter, c.width, c.height);
    ASSERT_GE(p.x, 0);
    ASSERT_LT(p.x, c.width);
    ASSERT_GE(p.y, 0);
    ASSERT_LT(p.y, c.height);
    EXPECT_EQ(frame.image.at(p.x, p.y), bytes(color));
    EXPECT_EQ(idAt(frame, p), 0);
    EXPECT_FALSE(ballAt(frame, p));
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerUnlitBox, testing::ValuesIn(kUnlitBoxCases),
                         [](const auto& info) { return std::string(info.param.name); });

struct LitCase {
    const char* name;
    glm::vec3 cameraPos;
    glm::vec3 lightDirection;
    float cosine; // between the visible face's normal and the way to the light
};

// A box whose +Z face is at z = 0.5 and a lit plane's underside, seen by a
// camera on the axis, so the visible normal is known by hand.
const LitCase kLitCases[] = {
    {"FaceLitHeadOn", {0, 1, 5}, {0, 0, -1}, 1.0f},
    {"FaceLitAt60Degrees", {0, 1, 5}, {0, -std::sqrt(3.0f), -1}, 0.5f},
    {"FaceInShadowSide", {0, 1, 5}, {0, 0, 1}, 0.0f},
    // From inside, the far (-Z) face's normal is turned to the viewer (+Z), so a light from behind lights it.
    {"InsideFaceTurnsToTheViewer", {0, 1, 0}, {0, 0, -1}, 1.0f},
};

class ReferenceTracerLit : public testing::TestWithParam<LitCase> {};

TEST_P(ReferenceTracerLit, FollowsTheLightingFormula) {
    const LitCase& c = GetParam();
    Scene scene = emptyScene(c.cameraPos, c.cameraPos - glm::vec3(0, 0, 1));
    Object box = unlitBox({0, 1, 0}, {2, 2, 1}, {0.8f, 0.5f, 0.3f});
    box.unlit = false;
    scene.objects.push_back(box);
    scene.lights = {{LightType::Directional, c.lightDirection, {1.0f, 0.9f, 0.7f}}};
    scene.ambient = 0.2f;

    const ReferenceFrame frame = traceReference(scene, 64, 48, 0.0);
    const glm::vec3 lin = srgbToLinear(box.color) * (scene.ambient + srgbToLinear(scene.lights[0].color) * c.cosine);
    const glm::ivec3 expected(bytes(linearToSrgb(glm::clamp(lin, 0.0f, 1.0f))));
    const glm::ivec3 got(frame.image.at(32, 24));
    // One unit: the test's float sRGB may round to the other side of the tracer's double.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1) << "channel " << i;
    EXPECT_EQ(frame.objectId[24 * 64 + 32], 0);
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerLit, testing::ValuesIn(kLitCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ReferenceTracerLit, PlaneIsTwoSided) {
    // Seen from below, the plane's normal faces down, away from a light that shines down: ambient only.
    Scene scene = emptyScene({0, -2, 0}, {0, 0, 0});
    Object plane;
    plane.shape = Shape::Plane;
    plane.size = {10, 0, 10};
    plane.color = {0.6f, 0.6f, 0.6f};
    scene.objects.push_back(plane);
    scene.lights = {{LightType::Directional, {0, -1, 0}, {1, 1, 1}}};
    scene.ambient = 0.3f;
    const ReferenceFrame below = traceReference(scene, 32, 32, 0.0);
    const glm::vec3 ambientOnly = linearToSrgb(srgbToLinear(plane.color) * 0.3f);
    EXPECT_NEAR(below.image.at(16, 16).x, bytes(ambientOnly).x, 1);

    scene.camera = {{0, 2, 0}, {0, 0, 0}, 60.0f};
    const ReferenceFrame above = traceReference(scene, 32, 32, 0.0);
    const glm::vec3 fullyLit = linearToSrgb(glm::min(srgbToLinear(plane.color) * 1.3f, glm::vec3(1.0f)));
    EXPECT_NEAR(above.image.at(16, 16).x, bytes(fullyLit).x, 1);
}

TEST(ReferenceTracerSky, ConstantSkyFillsEmptySceneAndTheBall) {
    Scene scene = emptyScene({0, 1, 6}, {0, 1, 0});
    scene.mirrors[0].center = {0, 1, 0}; // in view: a full mirror of a constant sky shows that same colour
    const ReferenceFrame frame = traceReference(scene, 96, 64, 0.0);
    int ballPixels = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 96; ++x) {
            ASSERT_EQ(frame.image.at(x, y), bytes(kSkyColor)) << "at " << x << ", " << y;
            ASSERT_EQ(frame.objectId[y * 96 + x], -1);
            ballPixels += frame.ballMask[y * 96 + x];
        }
    }
    EXPECT_GT(ballPixels, 100);
}

TEST(ReferenceTracerSky, GradientIsHalfwayAtTheHorizon) {
    Scene scene = emptyScene({0, 1, 0}, {0, 1, -1});
    scene.sky = {{0.2f, 0.4f, 1.0f}, {1.0f, 0.8f, 0.6f}};
    // Odd height: the middle row's centre ray is exactly horizontal.
    const ReferenceFrame frame = traceReference(scene, 33, 101, 0.0);
    EXPECT_EQ(frame.image.at(16, 50), bytes(glm::mix(scene.sky.bottom, scene.sky.top, 0.5f)));
    EXPECT_GT(frame.image.at(16, 0).z, frame.image.at(16, 100).z); // the top is the top colour
}

struct MirrorCase {
    const char* name;
    float reflectance;
    bool lit;
    glm::vec3 lightDirection;
    float cosine; // for the box's -Z face, which the reflected ray meets
};

const MirrorCase kMirrorCases[] = {
    {"FullMirror", 1.0f, false, {0, -1, 0}, 0.0f},
    {"HalfMirror", 0.5f, false, {0, -1, 0}, 0.0f},
    {"LitFaceTowardsTheLight", 1.0f, true, {0, 0, 1}, 1.0f},
    {"LitFaceAwayFromTheLight", 0.8f, true, {0, 0, -1}, 0.0f},
};

class ReferenceTracerBall : public testing::TestWithParam<MirrorCase> {};

TEST_P(ReferenceTracerBall, CentreShowsWhatIsBehindTheCamera) {
    const MirrorCase& c = GetParam();
    Scene scene = emptyScene({0, 1, 6}, {0, 1, 0});
    scene.mirrors[0].center = {0, 1, 0};
    scene.mirrors[0].reflectance = c.reflectance;
    scene.lights = {{LightType::Directional, c.lightDirection, {1.0f, 1.0f, 0.8f}}};
    scene.ambient = 0.25f;
    Object box = unlitBox({0, 1, 9}, {3, 3, 0.5f}, {0.15f, 0.75f, 0.8f});
    box.unlit = !c.lit;
    scene.objects.push_back(box);

    const ReferenceFrame frame = traceReference(scene, 64, 48, 0.0);
    const glm::ivec2 p = projectToPixel(scene.camera, scene.mirrors[0].center, 64, 48);
    ASSERT_TRUE(ballAt(frame, p));
    EXPECT_EQ(idAt(frame, p), 0);
    glm::vec3 lin = srgbToLinear(box.color);
    if (c.lit) lin *= scene.ambient + srgbToLinear(scene.lights[0].color) * c.cosine;
    const glm::ivec3 want(bytes(linearToSrgb(glm::clamp(c.reflectance * lin, 0.0f, 1.0f))));
    const glm::ivec3 got(frame.image.at(p.x, p.y));
    if (!c.lit && c.reflectance == 1.0f) {
        EXPECT_EQ(got, want); // a full mirror shows an unlit colour exactly
    } else {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1) << "float vs double rounding";
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerBall, testing::ValuesIn(kMirrorCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ReferenceTracerBall, NearestHitWins) {
    Scene scene = emptyScene({0, 1, 6}, {0, 1, 0});
    scene.mirrors[0].center = {0, 1, 0};
    scene.objects.push_back(unlitBox({0, 1, 2}, {0.4f, 0.4f, 0.4f}, {1, 0, 0}));     // in front of the ball
    scene.objects.push_back(unlitBox({2.5f, 1, -3}, {0.5f, 0.5f, 0.5f}, {0, 1, 0})); // beside, behind it
    scene.objects.push_back(unlitBox({0, 1.6f, -3}, {0.3f, 0.3f, 0.3f}, {0, 0, 1})); // hidden by the ball
    const ReferenceFrame frame = traceReference(scene, 160, 120, 0.0);

    const glm::ivec2 front = projectToPixel(scene.camera, {0, 1, 2}, 160, 120);
    EXPECT_EQ(idAt(frame, front), 0);
    EXPECT_FALSE(ballAt(frame, front));
    EXPECT_EQ(idAt(frame, projectToPixel(scene.camera, {2.5f, 1, -3}, 160, 120)), 1);
    EXPECT_TRUE(ballAt(frame, projectToPixel(scene.camera, {0, 1.6f, -3}, 160, 120)));
    for (int id : frame.objectId) EXPECT_NE(id, 2);
}

TEST(ReferenceTracerChecker, CellsAlternateFromThePlaneCentre) {
    Scene scene = emptyScene({0.3f, 6, 4}, {0.3f, 0, -0.2f});
    Object plane;
    plane.shape = Shape::Plane;
    plane.center = {0.3f, 0, -0.2f}; // off the origin: cells count from the plane's centre
    plane.size = {6, 0, 6};
    plane.color = {0.9f, 0.9f, 0.85f};
    plane.checker = Checker{{0.2f, 0.25f, 0.3f}, 1.0f};
    plane.unlit = true;
    scene.objects.push_back(plane);
    const ReferenceFrame frame = traceReference(scene, 320, 240, 0.0);

    for (int i = -3; i < 3; ++i) {
        for (int j = -3; j < 3; ++j) {
            const glm::vec3 cell = plane.center + glm::vec3(i + 0.5f, 0, j + 0.5f);
            const glm::ivec2 p = projectToPixel(scene.camera, cell, 320, 240);
            const bool even = (i + j) % 2 == 0;
            EXPECT_EQ(frame.image.at(p.x, p.y), bytes(even ? plane.color : plane.checker->color))
                << "cell " << i << ", " << j;
        }
    }
    // Just past the plane's +X edge there is sky.
    EXPECT_EQ(idAt(frame, projectToPixel(scene.camera, plane.center + glm::vec3(3.2f, 0, 0), 320, 240)), -1);
}

struct OrbitCase {
    const char* name;
    double timeS;
    glm::vec3 expected; // worked by hand: +X about +Y, counter-clockwise seen from above
};

const OrbitCase kOrbitCases[] = {
    {"Start", 0.0, {2, 0.5f, 0}},
    {"QuarterTurn", 2.0, {0, 0.5f, -2}},
    {"HalfTurn", 4.0, {-2, 0.5f, 0}},
    {"ThreeQuarters", 6.0, {0, 0.5f, 2}},
};

class ReferenceTracerOrbit : public testing::TestWithParam<OrbitCase> {};

TEST_P(ReferenceTracerOrbit, ObjectIsWhereTheOrbitPutsIt) {
    Scene scene = emptyScene({0, 9, 3}, {0, 0, 0});
    Object moon;
    moon.shape = Shape::Sphere;
    moon.center = {2, 0.5f, 0};
    moon.radius = 0.3f;
    moon.color = {0.95f, 0.95f, 0.3f};
    moon.unlit = true;
    moon.orbit = Orbit{{0, 0.5f, 0}, {0, 1, 0}, 8.0f};
    scene.objects.push_back(moon);
    const ReferenceFrame frame = traceReference(scene, 200, 200, GetParam().timeS);

    const glm::ivec2 p = projectToPixel(scene.camera, GetParam().expected, 200, 200);
    EXPECT_EQ(idAt(frame, p), 0);
    EXPECT_EQ(frame.image.at(p.x, p.y), bytes(moon.color));
    // Only one place holds it: the opposite point of the orbit is empty.
    const glm::vec3 opposite = 2.0f * moon.orbit->center - GetParam().expected;
    EXPECT_EQ(idAt(frame, projectToPixel(scene.camera, opposite, 200, 200)), -1);
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerOrbit, testing::ValuesIn(kOrbitCases),
                         [](const auto& info) { return std::string(info.param.name); });

struct VerticalCase {
    const char* name;
    glm::vec3 cameraPos, target;
    glm::vec3 up;    // the convention's up for this view
    glm::vec3 atTop; // a box that must land in the upper half of the image
    glm::vec3 atRight;
};

const VerticalCase kVerticalCases[] = {
    {"StraightDown", {0, 10, 0}, {0, 0, 0}, {0, 0, -1}, {0, 0, -2}, {2, 0, 0}},
    {"NearlyDown", {0, 10, 0}, {0.005f, 0, 0}, {0, 0, -1}, {0, 0, -2}, {2, 0, 0}},
    {"StraightUp", {0, 0, 0}, {0, 10, 0}, {0, 0, 1}, {0, 10, 2}, {2, 10, 0}},
};

class ReferenceTracerCamera : public testing::TestWithParam<VerticalCase> {};

TEST_P(ReferenceTracerCamera, VerticalViewsUseTheZUpConvention) {
    const VerticalCase& c = GetParam();
    Scene scene = emptyScene(c.cameraPos, c.target);
    scene.objects.push_back(unlitBox(c.atTop, {0.6f, 0.6f, 0.6f}, {1, 0, 0}));
    scene.objects.push_back(unlitBox(c.atRight, {0.6f, 0.6f, 0.6f}, {0, 1, 0}));
    const ReferenceFrame frame = traceReference(scene, 160, 120, 0.0);

    const glm::ivec2 top = projectToPixel(scene.camera, c.atTop, 160, 120, c.up);
    const glm::ivec2 right = projectToPixel(scene.camera, c.atRight, 160, 120, c.up);
    EXPECT_LT(top.y, 60);
    EXPECT_GT(right.x, 80);
    EXPECT_EQ(idAt(frame, top), 0);
    EXPECT_EQ(idAt(frame, right), 1);
    EXPECT_EQ(frame.image.at(top.x, top.y), glm::u8vec3(255, 0, 0));
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerCamera, testing::ValuesIn(kVerticalCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ReferenceTracerDemo, BallShowsTheBoxBehindTheViewer) {
    const Scene scene = demoScene();
    // At t = 0 the moon hangs between the viewer and the ball's centre; half a period on it is behind.
    const ReferenceFrame frame = traceReference(scene, 640, 360, 4.0);
    const glm::ivec2 p = projectToPixel(scene.camera, scene.mirrors[0].center, 640, 360);
    ASSERT_TRUE(ballAt(frame, p));
    const int id = idAt(frame, p);
    ASSERT_GE(id, 0);
    EXPECT_TRUE(scene.objects[id].unlit);
    EXPECT_EQ(frame.image.at(p.x, p.y), bytes(scene.objects[id].color));
}

// ---- image comparison ----

TEST(ReferenceImageCompare, ErodeRemovesABandAndKeepsTheFrameEdge) {
    std::vector<std::uint8_t> square(20 * 20, 0);
    for (int y = 5; y < 15; ++y)
        for (int x = 5; x < 15; ++x) square[y * 20 + x] = 1;
    const std::vector<std::uint8_t> eroded = erode(square, 20, 20, 2);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x)
            EXPECT_EQ(eroded[y * 20 + x], x >= 7 && x < 13 && y >= 7 && y < 13) << x << ", " << y;

    const std::vector<std::uint8_t> full(20 * 20, 1);
    EXPECT_EQ(erode(full, 20, 20, 3), full);
    EXPECT_EQ(erode(square, 20, 20, 0), square);
    EXPECT_EQ(invert(invert(square)), square);
    EXPECT_EQ(invert(square)[0], 1);
    EXPECT_EQ(invert(square)[10 * 20 + 10], 0);
}

TEST(ReferenceImageCompare, PaletteSnapsToNearest) {
    const std::vector<glm::u8vec3> palette{{0, 0, 0}, {255, 0, 0}, {0, 0, 255}};
    EXPECT_EQ(nearestPaletteIndex({200, 30, 20}, palette), 1);
    EXPECT_EQ(nearestPaletteIndex({10, 10, 10}, palette), 0);
    EXPECT_EQ(nearestPaletteIndex({128, 0, 128}, palette), 1); // a tie goes to the lower index
    EXPECT_EQ(nearestPaletteIndex({1, 2, 3}, {}), -1);

    Scene scene = emptyScene({0, 1, 6}, {0, 1, 0});
    scene.objects.push_back(unlitBox({}, {1, 1, 1}, kSkyColor)); // a duplicate is listed once
    Object plane;
    plane.color = {1, 1, 1};
    plane.checker = Checker{{0, 0, 0}, 1.0f};
    scene.objects.push_back(plane);
    const std::vector<glm::u8vec3> fromScene = scenePalette(scene);
    ASSERT_EQ(fromScene.size(), 3u);
    EXPECT_EQ(fromScene[0], bytes(kSkyColor));
    EXPECT_EQ(fromScene[1], glm::u8vec3(255));
    EXPECT_EQ(fromScene[2], glm::u8vec3(0));
}

TEST(ReferenceImageCompare, SnappedMatchCountsInsideTheErodedMask) {
    RgbImage a{10, 10, std::vector<std::uint8_t>(300, 0)};
    RgbImage b = a;
    auto set = [](RgbImage& image, int x, int y, glm::u8vec3 c) {
        for (int i = 0; i < 3; ++i) image.rgb[3 * (y * 10 + x) + i] = c[i];
    };
    set(b, 5, 5, {240, 10, 10}); // inside the eroded mask: a real mismatch
    set(b, 1, 1, {240, 10, 10}); // in the band by the mask's edge: ignored
    set(b, 6, 6, {20, 5, 5});    // a different byte, but it snaps to the same colour
    std::vector<std::uint8_t> mask(100, 0);
    for (int y = 1; y < 9; ++y)
        for (int x = 1; x < 9; ++x) mask[y * 10 + x] = 1;
    const std::vector<glm::u8vec3> palette{{0, 0, 0}, {255, 0, 0}};

    const MatchStats stats = snappedMatch(a, b, mask, palette, 1);
    EXPECT_EQ(stats.pixels, 36);
    EXPECT_EQ(stats.matching, 35);
    EXPECT_DOUBLE_EQ(stats.share(), 35.0 / 36.0);
    EXPECT_EQ(snappedMatch(a, b, std::vector<std::uint8_t>(100, 0), palette, 0).share(), 0.0); // nothing compared
    EXPECT_THROW(snappedMatch(a, RgbImage{5, 5, std::vector<std::uint8_t>(75)}, mask, palette, 0),
                 std::invalid_argument);
}

TEST(ReferenceImageCompare, WritesPngAndPpm) {
    const auto dir = std::filesystem::temp_directory_path() / ("dimple_reference_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const RgbImage image{4, 2, std::vector<std::uint8_t>(24, 200)};
    ASSERT_TRUE(writeDebugImage((dir / "frame.png").string(), image));
    ASSERT_TRUE(writeDebugImage((dir / "frame.ppm").string(), image));
    std::ifstream png(dir / "frame.png", std::ios::binary);
    char signature[4] = {};
    png.read(signature, 4);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG");
    EXPECT_EQ(std::filesystem::file_size(dir / "frame.ppm"), std::string("P6\n4 2\n255\n").size() + 24);
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace dimple::test
