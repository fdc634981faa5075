// The corrected search runs once per block of pixels and the shading pass
// takes it up between blocks (MirrorPass, shaders/corrected_reflection.glsl).
// Issue #16's guards for shading at reduced rate: the picture stays close to
// every pixel searching for itself, and reflected edges stay as sharp.

#include "gl/gl_fixture.h"
#include "gl/mirror_mask.h"
#include "scene/normal_map_file.h"
#include "scene/scene_json.h"
#include "support/scene_builders.h"
#include "support/source_tree.h"

#include <cmath>
#include <cstdio>

namespace dimple::test {
namespace {

struct Pictures {
    RgbImage blocks, everyPixel;
    std::vector<std::uint8_t> mirror;
};

// The same frame searched per block (the default) and by every pixel.
Pictures render(const Scene& scene, const FrameRequest& request) {
    render::Renderer blocks({request.cubeSize}, flatNormalMap(64, 32));
    render::RendererOptions everyPixel(request.cubeSize);
    everyPixel.mirrorSearchScale = 1;
    render::Renderer full(everyPixel, flatNormalMap(64, 32));
    return {renderFrame(blocks, scene, request), renderFrame(full, scene, request), mirrorMask(full, scene, request)};
}

double psnrInside(const RgbImage& a, const RgbImage& b, const std::vector<std::uint8_t>& mask) {
    double squares = 0.0;
    long long samples = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        for (std::size_t c = 0; c < 3; ++c) {
            const double d = double(a.rgb[3 * i + c]) - double(b.rgb[3 * i + c]);
            squares += d * d;
        }
        samples += 3;
    }
    const double mse = squares / double(samples);
    return mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
}

class MirrorSearchRate : public GlTest {};

// The measure: 38 dB inside the mirror, against full-rate shading of
// the same frame, in the close-up it was made for.
TEST_F(MirrorSearchRate, TheCloseUpStaysWithin38DbOfEveryPixelSearching) {
    const Result<Scene> scene = loadSceneFile(sourcePath("scenes/close-up.json"));
    ASSERT_TRUE(scene.ok()) << (scene ? "" : scene.error().message);
    FrameRequest request;
    request.size = {1280, 720};
    request.cubeSize = 0; // auto, as `dimple` runs it: 1024 here
    const Pictures p = render(*scene, request);
    const double psnr = psnrInside(p.blocks, p.everyPixel, p.mirror);
    std::printf("close-up, per block against every pixel: %.1f dB inside the mirror\n", psnr);
    EXPECT_GE(psnr, 38.0);
}

// Along a row of the mirror: the pixels between 1/8 and 7/8 of the way from
// black to white (how wide the reflected edge is drawn) and the first white
// one (where it is). The 4 pixels nearest the mirror's outline are left out,
// where it meets the black sky.
struct EdgeRow {
    int soft = 0;
    int firstBright = -1;
    bool dark = false;
};

EdgeRow edgeRow(const RgbImage& image, const std::vector<std::uint8_t>& mask, int y) {
    int first = image.width, last = -1;
    for (int x = 0; x < image.width; ++x)
        if (mask[std::size_t(y) * std::size_t(image.width) + std::size_t(x)]) first = std::min(first, x), last = x;
    EdgeRow row;
    constexpr int kOutline = 4;
    for (int x = first + kOutline; x <= last - kOutline; ++x) {
        const glm::u8vec3 c = image.at(x, y);
        const int v = std::max({c.x, c.y, c.z});
        row.soft += v >= 32 && v <= 223;
        row.dark = row.dark || v < 32;
        if (row.firstBright < 0 && v > 223) row.firstBright = x;
    }
    return row;
}

// A white wall beside the camera, near the mirror, on a black sky: its
// reflected edge crosses the mirror's middle rows. Where the searches of
// neighbouring blocks disagree, as across that edge, a pixel searches
// itself, so the edge must be no wider than when every pixel does, and in
// the same place: to a pixel, for a single-precision hair either way. (The
// shading pass takes up a block's distance, never its colour, so what this
// holds is that nothing blends colours across the edge; interpolating
// distances across it shows in the close-up's PSNR above.)
TEST_F(MirrorSearchRate, AReflectedEdgeStaysAsSharp) {
    Scene scene;
    scene.sky = {glm::vec3(0.0f), glm::vec3(0.0f)};
    scene.camera = {{0.0f, 1.0f, 3.0f}, {0.0f, 1.0f, 0.0f}, 60.0f};
    scene.objects = {unlitBox({2.5f, 1.0f, 4.0f}, {3.0f, 10.0f, 3.0f}, glm::vec3(1.0f))};
    FrameRequest request;
    request.size = {1280, 720}; // the mirror 220 pixels in radius: large enough to search per block
    request.cubeSize = 0;
    const Pictures p = render(scene, request);
    int blocks = 0, everyPixel = 0;
    for (int y = request.size.y / 2 - 16; y <= request.size.y / 2 + 16; y += 2) {
        const EdgeRow a = edgeRow(p.blocks, p.mirror, y), b = edgeRow(p.everyPixel, p.mirror, y);
        ASSERT_TRUE(b.dark && b.firstBright >= 0) << "row " << y << " must cross the reflected edge";
        EXPECT_NEAR(a.firstBright, b.firstBright, 1) << "row " << y;
        blocks += a.soft;
        everyPixel += b.soft;
    }
    std::printf("reflected edge over 17 rows: %d soft pixels per block, %d searching every pixel\n", blocks,
                everyPixel);
    EXPECT_LE(blocks, everyPixel);
}

} // namespace
} // namespace dimple::test
