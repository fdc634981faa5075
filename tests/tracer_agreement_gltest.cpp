// The reference tracer judges the renderer's reflections, so where both
// shade the same thing they must agree: lit glTF materials seen directly,
// across the metallic-roughness range, under two lights.

#include "gl/gl_fixture.h"
#include "support/gltf_models.h"
#include "support/reference_tracer.h"
#include "support/scene_builders.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace dimple::test {
namespace {

constexpr int kWidth = 320, kHeight = 240;
// Silhouettes: which side of an edge a pixel centre falls, in float and in double.
constexpr int kSilhouetteBand = 2;
// The GPU shades in float, the tracer in double; both round to 8 bits.
constexpr int kTolerance = 2;

struct MaterialCase {
    const char* name;
    float metallic, roughness;
};

const MaterialCase kCases[] = {
    {"RoughDielectric", 0.0f, 1.0f},
    {"Metal", 1.0f, 0.5f},
    {"HalfMetal", 0.5f, 0.4f},
    {"Glossy", 0.0f, 0.2f}, // sharp highlights
};

void PrintTo(const MaterialCase& c, std::ostream* os) { *os << c.name; }

class TracerAgreesWithTheRenderer : public GlTest, public ::testing::WithParamInterface<MaterialCase> {};

TEST_P(TracerAgreesWithTheRenderer, OnLitGltfMaterials) {
    const MaterialCase& c = GetParam();
    Scene scene;
    scene.camera = {{2.5f, 2.0f, 3.5f}, {0.0f, 0.5f, 0.0f}, 55.0f};
    scene.sky = {{0.5f, 0.6f, 0.9f}, {0.5f, 0.6f, 0.9f}};
    scene.mirrors[0].center = {-1.2f, 0.8f, -1.5f};
    scene.mirrors[0].radius = 0.6f;
    scene.lights = {{LightType::Directional, {-0.4f, -1.0f, -0.3f}, {1.0f, 1.0f, 1.0f}, 1.0f},
                    {LightType::Directional, {0.6f, -0.3f, -0.8f}, {1.0f, 0.8f, 0.6f}, 0.6f}};
    GltfBuilder b;
    const int material = addPbrMaterial(b, {0.6f, 0.35f, 0.2f}, c.metallic, c.roughness);
    // A cube turned 45 degrees about Y (three faces and their edges in view) and a smooth sphere.
    b.addRootNode({{"mesh", addMesh(b, makeBox(), material)},
                   {"translation", {0.8, 0.5, 0.0}},
                   {"rotation", {0.0, 0.3826834, 0.0, 0.9238795}}});
    b.addRootNode({{"mesh", addMesh(b, makeUvSphere(64, 32), material)},
                   {"translation", {-0.5, 0.5, 0.8}},
                   {"scale", {0.5, 0.5, 0.5}}});
    scene.models.push_back({"lit.glb", loadBuilt(b)});
    scene.objects = {modelObject(0, {})};

    FrameRequest request;
    request.size = {kWidth, kHeight};
    const RgbImage gpu = renderFrame(scene, request);
    const ReferenceFrame ref = traceReference(scene, kWidth, kHeight, 0.0);

    std::vector<std::uint8_t> model(ref.objectId.size());
    for (std::size_t i = 0; i < model.size(); ++i) model[i] = ref.objectId[i] == 0 && !ref.ballMask[i];
    const std::vector<std::uint8_t> compared = erode(model, kWidth, kHeight, kSilhouetteBand);
    int pixels = 0, worst = 0;
    for (std::size_t i = 0; i < compared.size(); ++i) {
        if (!compared[i]) continue;
        ++pixels;
        for (std::size_t k = 3 * i; k < 3 * i + 3; ++k)
            worst = std::max(worst, std::abs(gpu.rgb[k] - ref.image.rgb[k]));
    }
    EXPECT_GT(pixels, 4000) << "the models must fill a fair part of the view";
    EXPECT_LE(worst, kTolerance);
}

INSTANTIATE_TEST_SUITE_P(Materials, TracerAgreesWithTheRenderer, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace dimple::test
