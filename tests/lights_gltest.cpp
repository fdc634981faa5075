// Point and spot lights as a person would check them on a lit white floor
// seen from straight above: the inverse square law with KHR_lights_punctual's
// range window, the window's zero at the range, a spot's smooth cone, and the
// reference tracer agreeing with the renderer under such lights.

#include "core/view_math.h"
#include "gl/gl_fixture.h"
#include "render/frame.h"
#include "scene/scene_json.h"
#include "support/gltf_builder.h"
#include "support/reference_tracer.h"
#include "support/temp_dir.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>

namespace dimple::test {
namespace {

constexpr glm::ivec2 kSize{320, 180};

// One step of 8-bit rounding, as the other picture tests allow: half a step
// from quantising after the sRGB encode, and the GPU's float curve may tip a
// value sitting near a half step to the other side.
constexpr int kByteTolerance = 1;

// A white floor at y = 0 under the given lights and nothing else: no
// ambient term and a black sky, so every lit pixel is the lights' alone.
Scene floorUnder(std::vector<Light> lights) {
    Scene scene;
    scene.camera.position = {0.0f, 6.0f, 0.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.sky.top = scene.sky.bottom = glm::vec3(0.0f);
    scene.ambient = 0.0f;
    scene.lights = std::move(lights);
    Object floor;
    floor.shape = Shape::Plane;
    floor.size = {40.0f, 0.0f, 40.0f};
    floor.color = glm::vec3(1.0f);
    scene.objects = {floor};
    return scene;
}

Light pointLight(glm::vec3 position, float intensity, float range = 0.0f) {
    Light light;
    light.type = LightType::Point;
    light.position = position;
    light.intensity = intensity;
    light.range = range;
    return light;
}

RgbImage renderFloor(const Scene& scene) {
    FrameRequest request{kSize};
    request.drawBall = false;
    return renderFrame(scene, request);
}

// The pixel that shows the floor near `world`, and the floor point its
// centre shows exactly, so the formulas are taken where the GPU took them.
struct FloorPixel {
    glm::ivec2 pixel;
    glm::vec3 world;
};

FloorPixel floorPixel(const Scene& scene, glm::vec3 world) {
    const glm::vec3 eye = scene.camera.position;
    const glm::mat4 viewProj = perspectiveInfinite(glm::radians(scene.camera.fovYDeg), float(kSize.x) / float(kSize.y),
                                                   render::kMainNearPlane) *
                               lookAlong(eye, scene.camera.target - eye);
    const glm::vec4 clip = viewProj * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    // Row 0 is the top of the image.
    const glm::ivec2 pixel(int(std::floor((ndc.x * 0.5f + 0.5f) * float(kSize.x))),
                           int(std::floor((0.5f - ndc.y * 0.5f) * float(kSize.y))));
    const glm::vec2 centre((float(pixel.x) + 0.5f) / float(kSize.x) * 2.0f - 1.0f,
                           1.0f - (float(pixel.y) + 0.5f) / float(kSize.y) * 2.0f);
    const glm::mat4 inverse = glm::inverse(viewProj);
    const auto unproject = [&](float z) {
        const glm::vec4 p = inverse * glm::vec4(centre, z, 1.0f);
        return glm::vec3(p) / p.w;
    };
    const glm::vec3 a = unproject(0.0f), b = unproject(0.5f);
    return {pixel, a + (b - a) * (a.y / (a.y - b.y))};
}

// KHR_lights_punctual's attenuation as its specification gives it: the
// inverse square, times max(min(1 - (d / range)^4, 1), 0) when a range is set.
double distanceFalloff(double d, double range) {
    const double window = range > 0.0 ? std::clamp(1.0 - std::pow(d / range, 4.0), 0.0, 1.0) : 1.0;
    return window / (d * d);
}

// The specification's spot cone: 0 outside the outer cone, 1 inside the
// inner, squared linear in the cosine between.
double coneFalloff(double cosAxis, double innerDeg, double outerDeg) {
    const double cosOuter = std::cos(glm::radians(outerDeg)), cosInner = std::cos(glm::radians(innerDeg));
    const double t = std::clamp((cosAxis - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
    return t * t;
}

// What a white Lambert floor point shows in linear light under a light of
// white colour whose falloff there is `falloff`: the scene's units make a
// square-on light of intensity 1 show its colour.
double floorLinear(const Light& light, glm::vec3 point, double falloff) {
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(light.position) - glm::dvec3(point));
    return double(light.intensity) * falloff * std::max(0.0, toLight.y);
}

int byteOf(double linear) {
    return int(std::lround(255.0 * linearToSrgb(glm::vec3(float(std::clamp(linear, 0.0, 1.0)))).x));
}

// The linear light a byte can have come from, within the tolerance.
double linearOfByte(double byte) { return srgbToLinear(glm::vec3(float(std::clamp(byte, 0.0, 255.0) / 255.0))).x; }

class Lights : public GlTest {};

constexpr float kFalloffRange = 4.0f, kFalloffIntensity = 1.6f;

// Light at two heights above the same floor pixel: the ratio of what it
// shows is the ratio of the specification's falloffs, the range window
// included (at 1.5 m and 3 m of a 4 m range it keeps 98% and 68%).
// lightAt(h): the light of intensity kFalloffIntensity and range
// kFalloffRange, h metres above the floor's origin, however it was made.
void expectFalloffAtTwoHeights(const std::function<Light(float)>& lightAt) {
    const float heights[2] = {1.5f, 3.0f};
    int bytes[2];
    double expected[2];
    glm::ivec2 pixel{};
    for (int i = 0; i < 2; ++i) {
        // The formula takes the light as meant, not as made: a light made
        // wrong must show.
        const Light meant = pointLight({0.0f, heights[i], 0.0f}, kFalloffIntensity, kFalloffRange);
        const Scene scene = floorUnder({lightAt(heights[i])});
        const FloorPixel below = floorPixel(scene, {0.0f, 0.0f, 0.0f});
        pixel = below.pixel;
        const double d = glm::distance(meant.position, below.world);
        expected[i] = floorLinear(meant, below.world, distanceFalloff(d, kFalloffRange));
        bytes[i] = int(renderFloor(scene).at(pixel.x, pixel.y).x);
    }
    // Lit well clear of black and of clipping, so the ratio is measured, not clamped.
    ASSERT_GT(bytes[1], 50);
    ASSERT_LT(bytes[0], 250);
    const double ratio = expected[0] / expected[1];
    const double lowest = linearOfByte(bytes[0] - kByteTolerance) / linearOfByte(bytes[1] + kByteTolerance);
    const double highest = linearOfByte(bytes[0] + kByteTolerance) / linearOfByte(bytes[1] - kByteTolerance);
    EXPECT_GE(ratio, lowest) << "bytes " << bytes[0] << ", " << bytes[1] << " at pixel " << pixel.x << "," << pixel.y;
    EXPECT_LE(ratio, highest) << "bytes " << bytes[0] << ", " << bytes[1] << " at pixel " << pixel.x << "," << pixel.y;
    // And each is the formula's own level.
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(bytes[i], byteOf(expected[i]), kByteTolerance) << "height " << heights[i];
}

TEST_F(Lights, PointLightFalloffMatchesTheSpecificationAtTwoDistances) {
    expectFalloffAtTwoHeights([](float height) {
        return pointLight({0.0f, height, 0.0f}, kFalloffIntensity, kFalloffRange);
    });
}

// The same light as a glTF file's KHR_lights_punctual point light, in
// candela (pi times the scene's units), placed by its node and brought in
// by a scene file's gltf object: the path a user's file takes.
TEST_F(Lights, AGltfFilesPointLightFallsOffAsTheSpecificationSays) {
    const TempDir dir;
    expectFalloffAtTwoHeights([&](float height) {
        GltfBuilder b;
        b.json["extensionsUsed"] = {"KHR_lights_punctual"};
        b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
            {{"type", "point"}, {"intensity", kFalloffIntensity * glm::pi<float>()}, {"range", kFalloffRange}}};
        b.addRootNode(
            {{"translation", {0.0f, height, 0.0f}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
        b.write(dir.file("lamp.glb"), true);
        std::ofstream(dir.file("scene.json")) << R"({"lights": [], "objects": [{"type": "gltf", "path": "lamp.glb"}]})";
        const Result<Scene> scene = loadSceneFile(dir.file("scene.json"));
        EXPECT_TRUE(scene.ok()) << (scene ? "" : scene.error().message);
        EXPECT_EQ(scene ? scene->lights.size() : 0u, 1u);
        return scene && !scene->lights.empty() ? scene->lights.front() : Light{};
    });
}

// A point light 1 m up with a 2.5 m range reaches the floor out to
// sqrt(2.5^2 - 1) = 2.29 m: inside, the formula's level, fading smoothly;
// outside, black, with no ambient term to hide it.
TEST_F(Lights, RangeWindowReachesZeroAtTheRange) {
    constexpr float kRange = 2.5f;
    const Light light = pointLight({0.0f, 1.0f, 0.0f}, 1.0f, kRange);
    const Scene scene = floorUnder({light});
    const RgbImage image = renderFloor(scene);
    int litBeyond = 0, darkWithin = 0, compared = 0;
    for (float x = 0.0f; x <= 3.2f; x += 0.02f) {
        const FloorPixel p = floorPixel(scene, {x, 0.0f, 0.0f});
        const double d = glm::distance(light.position, p.world);
        const int byte = image.at(p.pixel.x, p.pixel.y).x;
        ++compared;
        EXPECT_NEAR(byte, byteOf(floorLinear(light, p.world, distanceFalloff(d, kRange))), kByteTolerance)
            << "at " << p.world.x << " m, " << d << " m from the light";
        if (d >= kRange) litBeyond += byte != 0;
        if (d < 0.9 * kRange) darkWithin += byte == 0;
    }
    EXPECT_GT(compared, 100);
    EXPECT_EQ(litBeyond, 0);
    EXPECT_EQ(darkWithin, 0);
}

// A spot 2 m up pointing down, cones of 20 and 35 degrees: full light inside
// the inner cone, none outside the outer, and between them a ramp of many
// levels that follows the specification's curve rather than a step.
TEST_F(Lights, SpotConeIsBrightInsideDarkOutsideAndSmoothBetween) {
    Light spot = pointLight({0.0f, 2.0f, 0.0f}, 2.0f);
    spot.type = LightType::Spot;
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.innerConeDeg = 20.0f;
    spot.outerConeDeg = 35.0f;
    const Scene scene = floorUnder({spot});
    const RgbImage image = renderFloor(scene);
    std::set<int> ramp;
    int inside = 0, outside = 0, previous = 256;
    for (float x = 0.0f; x <= 2.0f; x += 0.01f) {
        const FloorPixel p = floorPixel(scene, {x, 0.0f, 0.0f});
        const glm::vec3 toPoint = glm::normalize(p.world - spot.position);
        const double angle = glm::degrees(std::acos(double(-toPoint.y)));
        const double d = glm::distance(spot.position, p.world);
        const double cone = coneFalloff(-toPoint.y, spot.innerConeDeg, spot.outerConeDeg);
        const int byte = image.at(p.pixel.x, p.pixel.y).x;
        EXPECT_NEAR(byte, byteOf(floorLinear(spot, p.world, distanceFalloff(d, 0.0) * cone)), kByteTolerance)
            << "at " << angle << " degrees off the axis";
        if (angle < spot.innerConeDeg) {
            ++inside;
            EXPECT_GT(byte, 100) << "at " << angle << " degrees";
        } else if (angle > spot.outerConeDeg) {
            ++outside;
            EXPECT_EQ(byte, 0) << "at " << angle << " degrees";
        } else {
            ramp.insert(byte);
            EXPECT_LE(byte, previous + kByteTolerance) << "at " << angle << " degrees: the ramp turned up";
        }
        previous = byte;
    }
    EXPECT_GT(inside, 10);
    EXPECT_GT(outside, 10);
    // The ramp is 0.67 m of floor, about 17 pixels at this size, each its
    // own level; a step at either cone would leave it two or three.
    EXPECT_GE(ramp.size(), 12u);
}

// A scene under a point light whose range ends inside the view, a spot and
// a weak sun, against the reference tracer: the same objects shaded by the
// same formulas, pixel for pixel away from silhouettes.
TEST_F(Lights, ReferenceTracerAgreesWithTheRendererUnderPointAndSpotLights) {
    Scene scene = floorUnder({});
    scene.camera.position = {0.0f, 3.0f, 6.0f};
    scene.camera.target = {0.0f, 0.5f, 0.0f};
    scene.sky.top = {0.3f, 0.4f, 0.6f};
    scene.ambient = 0.05f;
    scene.objects[0].checker = Checker{{0.3f, 0.3f, 0.3f}, 1.0f};
    Object box;
    box.shape = Shape::Box;
    box.center = {-1.5f, 0.5f, 0.0f};
    box.color = {0.9f, 0.3f, 0.2f};
    Object ball;
    ball.shape = Shape::Sphere;
    ball.center = {1.5f, 0.7f, 0.5f};
    ball.radius = 0.7f;
    ball.color = {0.2f, 0.7f, 0.9f};
    scene.objects.push_back(box);
    scene.objects.push_back(ball);
    Light bulb = pointLight({0.0f, 2.0f, 1.0f}, 2.0f, 4.0f);
    bulb.color = {1.0f, 0.9f, 0.7f};
    Light spot = pointLight({1.5f, 3.0f, 0.5f}, 4.0f);
    spot.type = LightType::Spot;
    spot.direction = {0.0f, -1.0f, -0.2f};
    spot.innerConeDeg = 10.0f;
    spot.outerConeDeg = 30.0f;
    Light sun;
    sun.intensity = 0.2f;
    scene.lights = {bulb, spot, sun};

    FrameRequest request{{640, 360}};
    request.drawBall = false;
    const RgbImage gpu = renderFrame(scene, request);
    const ReferenceFrame ref = traceReference(scene, request.size.x, request.size.y, 0.0, false);
    // Two pixels around silhouettes are left out, where a pixel centre may
    // fall on either side in the two renderers.
    std::vector<std::uint8_t> flat(ref.objectId.size()), sphere(ref.objectId.size());
    for (std::size_t i = 0; i < flat.size(); ++i) {
        flat[i] = ref.objectId[i] == 0 || ref.objectId[i] == 1;
        sphere[i] = ref.objectId[i] == 2;
    }
    // On the floor and the box both take the light at the same point with
    // the same normal: two levels, one for each side's rounding. Checker
    // edges, not eroded away, are a few percent of the pixels.
    const MatchStats flatStats = closeMatch(gpu, ref.image, flat, 2, 2);
    ASSERT_GT(flatStats.pixels, 50000);
    EXPECT_GT(flatStats.share(), 0.97) << flatStats.matching << " of " << flatStats.pixels;
    // Eight levels on the sphere, as for the directional light: its
    // interpolated mesh normals against the tracer's analytic ones.
    const MatchStats sphereStats = closeMatch(gpu, ref.image, sphere, 2, 8);
    ASSERT_GT(sphereStats.pixels, 2000);
    EXPECT_GT(sphereStats.share(), 0.97) << sphereStats.matching << " of " << sphereStats.pixels;
}

} // namespace
} // namespace dimple::test
