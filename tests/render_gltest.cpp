// What a person looking at a rendered frame would check: colours where the
// camera puts objects, the mirror showing what is behind the viewer, cube
// faces the right way round, and motion.

#include "core/view_math.h"
#include "gl/gl_fixture.h"
#include "support/reference_tracer.h"
#include "support/scene_builders.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace dimple::test {
namespace {

Scene emptyScene(glm::vec3 skyColor = {0.5f, 0.5f, 0.5f}) {
    Scene scene;
    scene.sky.top = scene.sky.bottom = skyColor;
    scene.objects.clear();
    return scene;
}

// One step of 8-bit rounding: the GPU writes unorm bytes from floats that
// went through the sRGB curve and back.
constexpr int kByteTolerance = 1;

void expectColor(const RgbImage& image, glm::ivec2 at, glm::vec3 color) {
    const glm::u8vec3 got = image.at(at.x, at.y);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(int(got[c]), int(std::lround(color[c] * 255.0f)), kByteTolerance)
            << "channel " << c << " at " << at.x << "," << at.y;
}

struct UnlitCase {
    const char* name;
    glm::vec3 center;
    glm::vec3 color;
};

class UnlitColour : public GlTest, public ::testing::WithParamInterface<UnlitCase> {};

TEST_P(UnlitColour, AppearsExactlyWhereTheCameraProjectsIt) {
    const UnlitCase& c = GetParam();
    Scene scene = emptyScene();
    scene.mirrors[0].center = {0, -50, 0}; // out of sight
    scene.objects.push_back(unlitBox(c.center, glm::vec3(0.6f), c.color));
    const FrameRequest request{{320, 180}};
    const RgbImage image = renderFrame(scene, request);
    expectColor(image, projectToPixel(scene, c.center, request.size), c.color);
}

INSTANTIATE_TEST_SUITE_P(Objects, UnlitColour,
                         ::testing::Values(UnlitCase{"red_near", {0, 1, 3}, {0.9f, 0.2f, 0.2f}},
                                           UnlitCase{"green_left", {-2, 1, 0}, {0.2f, 0.8f, 0.3f}},
                                           UnlitCase{"blue_far", {1.5f, 2, -6}, {0.1f, 0.3f, 0.95f}},
                                           UnlitCase{"grey_low", {0.5f, 0.2f, 1}, {0.5f, 0.5f, 0.5f}}),
                         [](const auto& info) { return std::string(info.param.name); });

class Mirror : public GlTest {};

TEST_F(Mirror, ShowsWhatIsBehindTheCameraAtItsCentre) {
    Scene scene = emptyScene();
    scene.camera = {{0, 1, 4}, {0, 1, 0}, 60};
    const glm::vec3 color{0.95f, 0.6f, 0.1f};
    scene.objects.push_back(unlitBox({0, 1, 9}, {4, 4, 0.5f}, color));
    for (ReflectionMode mode : {ReflectionMode::Centre, ReflectionMode::Corrected}) {
        FrameRequest request;
        request.reflections = mode;
        const RgbImage image = renderFrame(scene, request);
        expectColor(image, projectToPixel(scene, scene.mirrors[0].center, request.size), color);
    }
}

// A marker's pixels inside the mirror, as a centroid in image coordinates.
struct Blob {
    int pixels = 0;
    glm::vec2 centroid{0.0f};
};

Blob blobOf(const RgbImage& image, glm::vec3 color) {
    Blob b;
    const glm::ivec3 want = glm::ivec3(glm::round(color * 255.0f));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::ivec3 got(image.at(x, y));
            // Anti-aliasing is off, so a marker pixel is exact within
            // rounding; bilinear taps at its border blend, and are left out.
            if (glm::all(glm::lessThanEqual(glm::abs(got - want), glm::ivec3(2)))) {
                ++b.pixels;
                b.centroid += glm::vec2(float(x) + 0.5f, float(y) + 0.5f);
            }
        }
    if (b.pixels > 0) b.centroid /= float(b.pixels);
    return b;
}

struct FaceCase {
    const char* name;
    glm::vec3 axis;
};

class CubeFaceOrientation : public GlTest, public ::testing::WithParamInterface<FaceCase> {};

// The camera looks at the mirror from along `axis`, so the mirror's middle
// reflects the face of that axis. Two markers beside the axis, in two
// perpendicular directions, must appear where mirror geometry (the
// reference tracer) puts them: a face rendered flipped or rotated swaps or
// moves them.
TEST_P(CubeFaceOrientation, MarkersAppearWhereTheMirrorPutsThem) {
    const glm::vec3 axis = GetParam().axis;
    const glm::vec3 u = std::abs(axis.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 v = glm::cross(axis, u);
    Scene scene = emptyScene({0.5f, 0.5f, 0.5f});
    scene.mirrors[0].center = {0, 0, 0};
    scene.camera = {3.0f * axis, {0, 0, 0}, 60};
    // Far away, so the centre approximation's parallax (radius / distance)
    // moves them by well under a pixel; this tests orientation alone.
    const float distance = 60.0f;
    const glm::vec3 colorU{0.9f, 0.1f, 0.1f}, colorV{0.1f, 0.1f, 0.9f};
    scene.objects.push_back(unlitBox(distance * glm::normalize(axis + 0.35f * u), glm::vec3(6.0f), colorU));
    scene.objects.push_back(unlitBox(distance * glm::normalize(axis + 0.35f * v), glm::vec3(6.0f), colorV));

    FrameRequest request{{240, 240}};
    request.reflections = ReflectionMode::Centre;
    const RgbImage gpu = renderFrame(scene, request);
    const ReferenceFrame ref = traceReference(scene, request.size.x, request.size.y, 0.0);
    for (glm::vec3 color : {colorU, colorV}) {
        const Blob got = blobOf(gpu, color), want = blobOf(ref.image, color);
        ASSERT_GT(want.pixels, 20) << "the reference must see the marker";
        ASSERT_GT(got.pixels, 0) << "marker missing from the mirror";
        // Two pixels: the marker's edge texels are bilinear blends that the
        // exact-colour test drops, which can move a centroid by about one.
        EXPECT_LT(glm::distance(got.centroid, want.centroid), 2.0f)
            << "marker at " << got.centroid.x << "," << got.centroid.y << ", expected " << want.centroid.x << ","
            << want.centroid.y;
    }
}

INSTANTIATE_TEST_SUITE_P(Faces, CubeFaceOrientation,
                         ::testing::Values(FaceCase{"PosX", {1, 0, 0}}, FaceCase{"NegX", {-1, 0, 0}},
                                           FaceCase{"PosY", {0, 1, 0}}, FaceCase{"NegY", {0, -1, 0}},
                                           FaceCase{"PosZ", {0, 0, 1}}, FaceCase{"NegZ", {0, 0, -1}}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(Mirror, MovingObjectMovesInTheReflection) {
    Scene scene = emptyScene();
    scene.camera = {{0, 1, 4}, {0, 1, 0}, 50};
    const glm::vec3 color{0.2f, 0.9f, 0.2f};
    Object moon = unlitBox({2.5f, 1, 2.5f}, glm::vec3(0.8f), color);
    moon.orbit = Orbit{{0, 1, 0}, {0, 1, 0}, 8.0f};
    scene.objects.push_back(moon);
    FrameRequest early, later;
    later.timeS = 1.0;
    const Blob a = blobOf(renderFrame(scene, early), color);
    const Blob b = blobOf(renderFrame(scene, later), color);
    ASSERT_GT(a.pixels, 0);
    ASSERT_GT(b.pixels, 0);
    // An eighth of a turn moves the object by 1.35 m around the mirror; its
    // image must move by clearly more than rounding noise.
    EXPECT_GT(glm::distance(a.centroid, b.centroid), 3.0f);
}

// Straight up or down, the camera's up vector has to be chosen differently;
// a bad choice shows as NaN (black) or as no mirror at all.
TEST_F(Mirror, StraightDownAndUpCamerasRender) {
    Scene scene = emptyScene({0.3f, 0.6f, 0.3f});
    FrameRequest normals;
    normals.view = render::MirrorView::Normals;
    for (glm::vec3 position : {glm::vec3(0, 5, 0), glm::vec3(0, -3, 0)}) {
        scene.camera = {position, {0, 1, 0}, 60};
        // The mirror shows the constant sky, so the whole frame is that colour.
        const RgbImage shaded = renderFrame(scene);
        expectColor(shaded, {160, 90}, {0.3f, 0.6f, 0.3f});
        expectColor(shaded, {5, 5}, {0.3f, 0.6f, 0.3f});
        // The mirror is there, in the middle, facing the camera: its centre
        // shows the view-space normal (0, 0, 1) within two 8-bit steps, and
        // the frame's corner, past its outline, is black.
        const RgbImage view = renderFrame(scene, normals);
        const glm::vec3 shown = glm::vec3(view.at(160, 90)) / 255.0f * 2.0f - 1.0f;
        EXPECT_NEAR(glm::distance(shown, glm::vec3(0, 0, 1)), 0.0f, 0.02f) << position.y;
        EXPECT_EQ(view.at(5, 5), glm::u8vec3(0, 0, 0)) << position.y;
    }
}

// A tenth of a radius from the mirror its outline spans more than the view
// (its angular radius is 65 degrees, the view's corners 50); from inside
// there is no outside to see. In the normals view, which shows the mirror
// alone on black, that is no black pixel and nothing but black.
TEST_F(Mirror, FillsTheViewUpCloseAndVanishesFromInside) {
    Scene scene = emptyScene();
    FrameRequest normals;
    normals.view = render::MirrorView::Normals;
    const auto blackShare = [](const RgbImage& image) {
        int black = 0;
        for (std::size_t i = 0; i < image.rgb.size(); i += 3)
            black += image.rgb[i] == 0 && image.rgb[i + 1] == 0 && image.rgb[i + 2] == 0;
        return double(black) / double(image.width * image.height);
    };
    const glm::vec3 c = scene.mirrors[0].center;
    const float r = scene.mirrors[0].radius;
    scene.camera = {c + glm::vec3(0.3f, 0.2f, 1.0f) * (1.1f * r / glm::length(glm::vec3(0.3f, 0.2f, 1.0f))), c, 60};
    EXPECT_EQ(blackShare(renderFrame(scene, normals)), 0.0);
    scene.camera = {c + glm::vec3(0, 0, 0.5f * r), c + glm::vec3(0, 0, 2 * r), 60};
    EXPECT_EQ(blackShare(renderFrame(scene, normals)), 1.0);
}

} // namespace
} // namespace dimple::test

namespace dimple::test {
namespace {

// The lit demo scene against the reference tracer, outside the mirror: the
// same objects in the same places with the same shading. Pixels are compared
// directly rather than snapped to a palette, since lighting makes a gradient.
TEST_F(Mirror, LitSceneOutsideTheMirrorMatchesTheRayTracer) {
    const Scene scene = demoScene();
    FrameRequest request{{640, 360}};
    request.timeS = 2.0;
    const RgbImage gpu = renderFrame(scene, request);
    const ReferenceFrame ref = traceReference(scene, request.size.x, request.size.y, request.timeS);
    // Two pixels around every silhouette (the mirror's and the objects')
    // differ by the meshes' polygon error and by checker aliasing.
    std::vector<std::uint8_t> interior(ref.objectId.size());
    for (int y = 0; y < ref.image.height; ++y)
        for (int x = 0; x < ref.image.width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(ref.image.width) + std::size_t(x);
            interior[i] = ref.ballMask[i] ? 0 : 1;
        }
    interior = erode(interior, ref.image.width, ref.image.height, 2);
    int compared = 0, close = 0;
    for (int y = 0; y < ref.image.height; ++y)
        for (int x = 0; x < ref.image.width; ++x) {
            if (!interior[std::size_t(y) * std::size_t(ref.image.width) + std::size_t(x)]) continue;
            ++compared;
            const glm::ivec3 d = glm::abs(glm::ivec3(gpu.at(x, y)) - glm::ivec3(ref.image.at(x, y)));
            // Eight levels: interpolated mesh normals against analytic ones
            // shift diffuse shading by a few levels on the spheres.
            close += glm::all(glm::lessThanEqual(d, glm::ivec3(8)));
        }
    ASSERT_GT(compared, 100000);
    // Object and checker edges (one pixel wide, a few percent of the frame)
    // may land on either side in the two renderers.
    EXPECT_GT(double(close) / compared, 0.97) << close << " of " << compared;
}

} // namespace
} // namespace dimple::test
