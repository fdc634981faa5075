// The reference tracer judges the renderer's reflections, so where both
// shade the same thing they must agree: lit glTF materials seen directly,
// across the metallic-roughness range, under two lights; and base colour
// textures through their samplers and KHR_texture_transform, with vertex
// colours.

#include "gl/gl_fixture.h"
#include "scene/png_image.h"
#include "support/gltf_models.h"
#include "support/reference_tracer.h"
#include "support/scene_builders.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace dimple::test {
namespace {

using json = nlohmann::json;

constexpr int kWidth = 320, kHeight = 240;
// Silhouettes: which side of an edge a pixel centre falls, in float and in double.
constexpr int kSilhouetteBand = 2;
// The GPU shades in float, the tracer in double; both round to 8 bits.
constexpr int kTolerance = 2;

struct Agreement {
    int pixels = 0; // compared: the model's own, less a band at its silhouettes
    int worst = 0;  // the largest difference of any channel there
};

Agreement compare(const RgbImage& gpu, const ReferenceFrame& ref) {
    std::vector<std::uint8_t> model(ref.objectId.size());
    for (std::size_t i = 0; i < model.size(); ++i) model[i] = ref.objectId[i] == 0 && !ref.ballMask[i];
    const std::vector<std::uint8_t> compared = erode(model, kWidth, kHeight, kSilhouetteBand);
    Agreement a;
    for (std::size_t i = 0; i < compared.size(); ++i) {
        if (!compared[i]) continue;
        ++a.pixels;
        for (std::size_t k = 3 * i; k < 3 * i + 3; ++k)
            a.worst = std::max(a.worst, std::abs(gpu.rgb[k] - ref.image.rgb[k]));
    }
    return a;
}

// The scene rendered and traced at kWidth x kHeight agree to kTolerance on
// at least minPixels compared pixels (`why` says what would fill them).
void expectAgreement(const Scene& scene, int minPixels, const char* why) {
    FrameRequest request;
    request.size = {kWidth, kHeight};
    const Agreement a = compare(renderFrame(scene, request), traceReference(scene, kWidth, kHeight, 0.0));
    EXPECT_GT(a.pixels, minPixels) << why;
    EXPECT_LE(a.worst, kTolerance);
}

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

    expectAgreement(scene, 4000, "the models must fill a fair part of the view");
}

struct TextureCase {
    const char* name;
    int minFilter, magFilter, wrap; // GL enums, as the file holds them
    json transform;                 // KHR_texture_transform; null: none
};

// The last two under KHR_texture_transform's offset, rotation and scale at once.
const TextureCase kTextureCases[] = {
    {"NearestRepeat", 9728, 9728, 10497, nullptr},
    {"LinearRepeat", 9729, 9729, 10497, nullptr},
    {"LinearMirrored", 9729, 9729, 33648, {{"offset", {0.1, 0.2}}, {"rotation", 0.3}, {"scale", {1.5, 1.2}}}},
    {"LinearClamped", 9729, 9729, 33071, {{"offset", {-0.2, 0.1}}, {"rotation", -0.5}, {"scale", {1.8, 1.3}}}},
};

void PrintTo(const TextureCase& c, std::ostream* os) { *os << c.name; }

class TracerAgreesOnTextures : public GlTest, public ::testing::WithParamInterface<TextureCase> {};

// An unlit square filling most of the view, textured with 4x4 distinct
// texels (magnified, so no mip level is chosen) and tinted by vertex colours.
TEST_P(TracerAgreesOnTextures, OnAnUnlitTexturedSquare) {
    const TextureCase& c = GetParam();
    Image16 image;
    image.width = image.height = 4, image.channels = 4;
    for (int i = 0; i < 16; ++i)
        for (int v : {40 + 13 * i, 230 - 11 * i, (i * 67) % 256, 255}) image.pixels.push_back(std::uint16_t(v * 257));
    GltfBuilder b;
    const int material = addUnlitMaterial(b, glm::vec3(1.0f));
    const std::vector<float> colors = {1, 1, 1, 1, 0.9f, 0.6f, 1, 0.5f, 1, 1, 0.7f, 0.8f};
    const int mesh = addTexturedSquare(
        b, material, image,
        {{"minFilter", c.minFilter}, {"magFilter", c.magFilter}, {"wrapS", c.wrap}, {"wrapT", c.wrap}},
        {{"COLOR_0", b.addAccessor(colors, "VEC3", kGlFloat)}});
    if (!c.transform.is_null()) addTextureTransform(b, material, c.transform);
    b.addRootNode({{"mesh", mesh}});
    Scene scene;
    scene.camera = {{0.0f, 0.0f, 2.6f}, {0.0f, 0.0f, 0.0f}, 50.0f};
    scene.mirrors[0].center = {0.0f, -100.0f, 0.0f};
    scene.models.push_back({"textured.glb", loadBuilt(b)});
    scene.objects = {modelObject(0, {})};

    expectAgreement(scene, 20000, "the square must fill most of the view");
}

INSTANTIATE_TEST_SUITE_P(Samplers, TracerAgreesOnTextures, ::testing::ValuesIn(kTextureCases),
                         [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(Materials, TracerAgreesWithTheRenderer, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace dimple::test
