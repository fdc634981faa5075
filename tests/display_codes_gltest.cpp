// The exact-colour guarantee, on every 8-bit code: an unlit object and the
// sky come out exactly the sRGB codes the scene gives them. The main target
// stores sRGB codes that the GL encodes from linear light on each write
// (render/present_pass.h), so each code's trip through linear light and back
// is the driver's encode, and it must round every one back to itself.

#include "gl/gl_fixture.h"
#include "support/scene_builders.h"

#include <array>
#include <cstdint>

namespace dimple::test {
namespace {

constexpr int kCodes = 256;

// Code k in red, its opposite in green and k half way round in blue: each
// channel meets all 256 codes over k, and no two channels the same one.
glm::ivec3 codesOf(int k) { return {k, kCodes - 1 - k, (k + kCodes / 2) % kCodes}; }

glm::vec3 sceneColor(glm::ivec3 codes) { return glm::vec3(codes) / 255.0f; }

class DisplayCodes : public GlTest {};

TEST_F(DisplayCodes, EveryCodeOfAnUnlitObjectComesBackExactly) {
    // A 16x16 wall of unlit boxes facing the camera, one per code.
    constexpr int kSide = 16;
    constexpr float kPitch = 0.25f;
    Scene scene;
    scene.objects.clear();
    scene.mirrors[0].center = {0, -50, 0}; // out of sight
    scene.camera = {{0, 0, 5.5f}, {0, 0, 0}, 60};
    std::array<glm::vec3, kCodes> centers;
    for (int k = 0; k < kCodes; ++k) {
        centers[std::size_t(k)] = {(float(k % kSide) - 7.5f) * kPitch, (float(k / kSide) - 7.5f) * kPitch, 0.0f};
        scene.objects.push_back(unlitBox(centers[std::size_t(k)], glm::vec3(0.8f * kPitch), sceneColor(codesOf(k))));
    }
    // Each box some 10 pixels across, so its centre pixel is its own.
    const FrameRequest request{{256, 256}};
    const RgbImage image = renderFrame(scene, request);
    int wrong = 0;
    for (int k = 0; k < kCodes; ++k) {
        const glm::ivec2 at = projectToPixel(scene, centers[std::size_t(k)], request.size);
        const glm::ivec3 got(image.at(at.x, at.y));
        if (got == codesOf(k)) continue;
        ++wrong;
        ADD_FAILURE() << "box " << k << " shows " << got.r << "," << got.g << "," << got.b << ", not " << codesOf(k).r
                      << "," << codesOf(k).g << "," << codesOf(k).b;
    }
    EXPECT_EQ(wrong, 0);
}

TEST_F(DisplayCodes, EveryCodeOfAPlainSkyComesBackExactly) {
    Scene scene;
    scene.objects.clear();
    render::Renderer renderer({64}, flatNormalMap(8, 4));
    // Small frames: a sky of one colour is the same in every pixel.
    FrameRequest request{{8, 8}};
    request.drawBall = false;
    int wrong = 0;
    for (int k = 0; k < kCodes; ++k) {
        scene.sky.top = scene.sky.bottom = sceneColor(codesOf(k));
        const RgbImage image = renderFrame(renderer, scene, request);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                if (glm::ivec3(image.at(x, y)) != codesOf(k)) ++wrong;
        if (wrong > 0) {
            ADD_FAILURE() << "a sky of " << codesOf(k).r << "," << codesOf(k).g << "," << codesOf(k).b
                          << " shows otherwise in " << wrong << " pixels";
            break;
        }
    }
    EXPECT_EQ(wrong, 0);
}

} // namespace
} // namespace dimple::test
