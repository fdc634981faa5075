// Speckles must not grow (issue #16): a cheaper mirror pass may not buy its
// speed with sparkles. A speckle is a mirror pixel whose colour differs by
// more than 48 of 255 from each of its 8 neighbours (countSpeckles, the one
// definition #16 and #21 share). The demo scene and every accuracy scene are
// rendered corrected, as a person sees them by default, at the accuracy
// suite's conditions, and their speckles inside the mirror counted.
//
// The limits are the counts at 3ad53f5, before #16's mirror work, on Mesa
// llvmpipe. They are not figures the present code happened to reach: they
// are the state the issue forbids exceeding, so they stay fixed while the
// code changes. Each has a margin of kMargin speckles, for another GL's
// rounding: a speckle is a pixel on the edge of a reflected object or a
// checker cell, and a single-precision lookup that lands a hair to the other
// side of a texel boundary moves such a pixel in or out of the count. Two,
// against counts of 7 to 334, covers that and no real growth.

#include "gl/gl_fixture.h"
#include "gl/mirror_mask.h"
#include "scene/normal_map_file.h"
#include "support/accuracy_scenes.h"

#include <cstdio>
#include <map>
#include <string>

namespace dimple::test {
namespace {

constexpr int kWidth = 640, kHeight = 360, kCubeSize = 0; // the accuracy suite's: auto cube
constexpr int kSpeckleThreshold = 48;                     // the definition
constexpr int kMargin = 2;

// Speckles in each scene at 3ad53f5 (this test's own count, printed below).
const std::map<std::string, int> kBeforeSpeedWork = {
    {"demo", 56},           {"near_boxes", 102},  {"spheres_around", 149}, {"above_below", 182}, {"room", 129},
    {"grazing_close", 256}, {"grazing_low", 334}, {"far_objects", 7},      {"gltf_models", 118},
};

struct SpeckleScene {
    std::string name;
    Scene scene;
};

inline void PrintTo(const SpeckleScene& s, std::ostream* os) { *os << s.name; }

std::vector<SpeckleScene> speckleScenes() {
    std::vector<SpeckleScene> scenes{{"demo", demoScene()}};
    for (AccuracyScene& a : accuracyScenes()) scenes.push_back({a.name, std::move(a.scene)});
    return scenes;
}

class MirrorSpeckles : public GlTest, public ::testing::WithParamInterface<SpeckleScene> {};

TEST_P(MirrorSpeckles, NoMoreThanBeforeTheSpeedWork) {
    const SpeckleScene& s = GetParam();
    render::Renderer renderer({kCubeSize}, flatNormalMap(64, 32));
    FrameRequest request;
    request.size = {kWidth, kHeight};
    request.cubeSize = kCubeSize;
    const std::vector<std::uint8_t> mask = mirrorMask(renderer, s.scene, request);
    const int speckles = countSpeckles(renderFrame(renderer, s.scene, request), mask, kSpeckleThreshold);
    std::printf("speckles %-15s %d (%d before)\n", s.name.c_str(), speckles, kBeforeSpeedWork.at(s.name));
    EXPECT_LE(speckles, kBeforeSpeedWork.at(s.name) + kMargin);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MirrorSpeckles, ::testing::ValuesIn(speckleScenes()),
                         [](const auto& info) { return info.param.name; });

} // namespace
} // namespace dimple::test
