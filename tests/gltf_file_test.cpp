// glTF files that load: what a person would check of the asset dimple makes
// from them. Every file is built here (support/gltf_builder.h).

#include "scene/gltf_file.h"
#include "scene/png_image.h"
#include "support/gltf_builder.h"
#include "support/temp_dir.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace dimple {
namespace {

using test::GltfBuilder;
using test::kGlFloat;
using json = nlohmann::json;

// Float arithmetic of a few matrix products and normalisations.
constexpr float kEps = 1e-5f;

GltfAsset load(const GltfBuilder& b, bool binary = false) {
    test::TempDir dir;
    const std::string path = dir.file(binary ? "asset.glb" : "asset.gltf");
    b.write(path, binary);
    Result<GltfAsset> asset = loadGltf(path);
    EXPECT_TRUE(asset.ok()) << (asset ? "" : asset.error().message);
    if (!asset) return {};
    return std::move(*asset);
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float eps = kEps) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

// One triangle in the XY plane, counter-clockwise seen from +Z.
const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

TEST(GltfFile, HierarchyComposesParentTrsWithChildMatrix) {
    GltfBuilder b;
    const int mesh = b.addMesh({{"POSITION", b.addPositions(kTriangle)}});
    // Child: a column-major matrix translating by +1 in x.
    const int child = b.addNode({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1}}});
    const float h = std::sqrt(0.5f); // quaternion of 90 degrees about +Y: (0, sin 45, 0, cos 45)
    b.addRootNode(
        {{"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}, {"scale", {2, 2, 2}}, {"children", {child}}});
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.instances.size(), 1u);
    const glm::mat4& world = asset.instances[0].world;
    // (0,0,0) -> child (1,0,0) -> scale (2,0,0) -> 90 deg about Y (0,0,-2) -> translate (1,2,1).
    expectNear(glm::vec3(world * glm::vec4(0, 0, 0, 1)), {1, 2, 1});
    // (0,1,0) -> (1,1,0) -> (2,2,0) -> (0,2,-2) -> (1,4,1).
    expectNear(glm::vec3(world * glm::vec4(0, 1, 0, 1)), {1, 4, 1});
    EXPECT_FALSE(asset.instances[0].mirrored);
    // The triangle's corner (1,0,0) ends at (1,2,-1): the world bounds hold all three.
    expectNear(asset.boundsMin, {1, 2, -1});
    expectNear(asset.boundsMax, {1, 4, 1});
}

TEST(GltfFile, OneMeshManyNodesIsLoadedOnce) {
    GltfBuilder b;
    const int mesh = b.addMesh({{"POSITION", b.addPositions(kTriangle)}});
    for (int i = 0; i < 3; ++i) b.addRootNode({{"mesh", mesh}, {"translation", {i, 0, 0}}});
    const GltfAsset asset = load(b, true);
    ASSERT_EQ(asset.meshes.size(), 1u);
    ASSERT_EQ(asset.instances.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(asset.instances[std::size_t(i)].mesh, 0);
        EXPECT_FLOAT_EQ(asset.instances[std::size_t(i)].world[3].x, float(i));
    }
}

// z of each triangle's face normal: > 0 is counter-clockwise seen from +Z.
std::vector<float> windings(const GltfPrimitive& p) {
    std::vector<float> out;
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const glm::vec3 a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]],
                        c = p.positions[p.indices[t + 2]];
        out.push_back(glm::cross(b - a, c - a).z);
    }
    return out;
}

TEST(GltfFile, StripsAndFansTriangulateCounterClockwise) {
    // Normals are given, so the vertices stay shared and the indices show the order.
    GltfBuilder b;
    const int normals = b.addAccessor(std::vector<float>(15, 0.0f), "VEC3", kGlFloat);
    // A zigzag strip along +x, top row 0,2,4 and bottom row 1,3: its first triangle is counter-clockwise.
    const int strip = b.addMesh(
        {{"POSITION", b.addPositions({0, 1, 0, 0, 0, 0, 1, 1, 0, 1, 0, 0, 2, 1, 0})}, {"NORMAL", normals}}, -1, 5);
    // A fan around the origin, its rim counter-clockwise.
    const int fan = b.addMesh(
        {{"POSITION", b.addPositions({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0})}, {"NORMAL", normals}}, -1, 6);
    b.addRootNode({{"mesh", strip}});
    b.addRootNode({{"mesh", fan}});
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.meshes.size(), 2u);
    const GltfPrimitive& s = asset.meshes[0].primitives.at(0);
    EXPECT_EQ(s.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    for (const float z : windings(s)) EXPECT_GT(z, 0.0f);
    const GltfPrimitive& f = asset.meshes[1].primitives.at(0);
    EXPECT_EQ(f.indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    for (const float z : windings(f)) EXPECT_GT(z, 0.0f);
}

TEST(GltfFile, EveryIndexTypeGivesTheSameTriangles) {
    GltfBuilder b;
    const int positions = b.addPositions({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
    const int normals = b.addAccessor(std::vector<float>(12, 0.0f), "VEC3", kGlFloat); // keeps vertices shared
    const std::vector<std::uint8_t> u8 = {0, 1, 2, 0, 2, 3};
    const std::vector<std::uint16_t> u16(u8.begin(), u8.end());
    const std::vector<std::uint32_t> u32(u8.begin(), u8.end());
    for (const int indices :
         {b.addAccessor(u8, "SCALAR", test::kGlUnsignedByte), b.addAccessor(u16, "SCALAR", test::kGlUnsignedShort),
          b.addAccessor(u32, "SCALAR", test::kGlUnsignedInt)})
        b.addRootNode({{"mesh", b.addMesh({{"POSITION", positions}, {"NORMAL", normals}}, indices)}});
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.meshes.size(), 3u);
    for (const GltfMesh& m : asset.meshes) EXPECT_EQ(m.primitives.at(0).indices, u32);
}

TEST(GltfFile, NormalizedIntegersDecodeToUnitRange) {
    GltfBuilder b;
    const std::vector<std::uint8_t> uv8 = {0, 255, 51, 255, 255, 0};             // TEXCOORD_0: (0,1) (0.2,1) (1,0)
    const std::vector<std::uint16_t> uv16 = {0, 65535, 13107, 65535, 65535, 0};  // TEXCOORD_1: the same
    const std::vector<std::int8_t> normals = {0, 0, 127, 0, 0, 127, 0, 0, -128}; // -128 clamps to -1
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addPositions(kTriangle)},
                                       {"TEXCOORD_0", b.addAccessor(uv8, "VEC2", test::kGlUnsignedByte, true)},
                                       {"TEXCOORD_1", b.addAccessor(uv16, "VEC2", test::kGlUnsignedShort, true)},
                                       {"NORMAL", b.addAccessor(normals, "VEC3", test::kGlByte, true)}})}});
    const GltfAsset asset = load(b);
    const GltfPrimitive& p = asset.meshes.at(0).primitives.at(0);
    ASSERT_EQ(p.texcoords0.size(), 3u);
    ASSERT_EQ(p.texcoords1.size(), 3u);
    for (const auto* uv : {&p.texcoords0, &p.texcoords1}) {
        EXPECT_FLOAT_EQ((*uv)[0].x, 0.0f);
        EXPECT_FLOAT_EQ((*uv)[0].y, 1.0f);
        EXPECT_NEAR((*uv)[1].x, 0.2f, 1e-6f);
        EXPECT_FLOAT_EQ((*uv)[2].x, 1.0f);
    }
    EXPECT_FLOAT_EQ(p.normals[0].z, 1.0f);
    EXPECT_FLOAT_EQ(p.normals[2].z, -1.0f);
}

TEST(GltfFile, InterleavedAttributesFollowByteStride) {
    GltfBuilder b;
    // position xyz, then a pad of 3 floats that must be skipped: stride 24.
    const std::vector<float> interleaved = {0, 0, 0, 9, 9, 9, 1, 0, 0, 9, 9, 9, 0, 1, 0, 9, 9, 9};
    const int view = b.addView(interleaved, 24);
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addAccessorOn(view, 0, 3, "VEC3", kGlFloat)}})}});
    const GltfAsset asset = load(b);
    const GltfPrimitive& p = asset.meshes.at(0).primitives.at(0);
    ASSERT_EQ(p.positions.size(), 3u);
    expectNear(p.positions[1], {1, 0, 0});
    expectNear(p.positions[2], {0, 1, 0});
}

TEST(GltfFile, SparseAccessorsOverrideTheNamedElements) {
    GltfBuilder b;
    const int base = b.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    const int indices = b.addView(std::vector<std::uint16_t>{1, 3});
    const int values = b.addView(std::vector<float>{5, 5, 5, 7, 7, 7});
    b.json["accessors"][base]["sparse"] = {{"count", 2},
                                           {"indices", {{"bufferView", indices}, {"componentType", 5123}}},
                                           {"values", {{"bufferView", values}}}};
    const int normals = b.addAccessor(std::vector<float>(12, 0.0f), "VEC3", kGlFloat); // keeps vertices as they are
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", base}, {"NORMAL", normals}})}});
    const GltfAsset asset = load(b);
    const GltfPrimitive& p = asset.meshes.at(0).primitives.at(0);
    ASSERT_EQ(p.positions.size(), 4u);
    expectNear(p.positions[0], {0, 0, 0});
    expectNear(p.positions[1], {5, 5, 5});
    expectNear(p.positions[2], {0, 1, 0});
    expectNear(p.positions[3], {7, 7, 7});
}

TEST(GltfFile, MissingNormalsBecomeFlatNormals) {
    GltfBuilder b;
    // Two triangles sharing an edge, folded 90 degrees: one faces +Z, the other +X.
    const int positions = b.addPositions({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, -1});
    const int indices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR", test::kGlUnsignedShort);
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", positions}}, indices)}});
    const GltfAsset asset = load(b);
    const GltfPrimitive& p = asset.meshes.at(0).primitives.at(0);
    ASSERT_EQ(p.positions.size(), 6u) << "the shared vertices are split, one set per face";
    ASSERT_EQ(p.normals.size(), 6u);
    for (int v = 0; v < 3; ++v) expectNear(p.normals[std::size_t(v)], {0, 0, 1});
    for (int v = 3; v < 6; ++v) expectNear(p.normals[std::size_t(v)], {-1, 0, 0});
}

TEST(GltfFile, NegativeScaleNodeIsFlaggedMirrored) {
    GltfBuilder b;
    const int mesh = b.addMesh({{"POSITION", b.addPositions(kTriangle)}});
    b.addRootNode({{"mesh", mesh}, {"scale", {-1, 1, 1}}});
    b.addRootNode({{"mesh", mesh}, {"scale", {-1, -1, 1}}}); // two flips: a rotation, not a mirror
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.instances.size(), 2u);
    EXPECT_TRUE(asset.instances[0].mirrored);
    EXPECT_FALSE(asset.instances[1].mirrored);
}

// 4x4 PNG: top-left red, top-right green, bottom-left blue, bottom-right white.
std::vector<std::uint8_t> quadrantPng() {
    Image16 image;
    image.width = image.height = 4;
    image.channels = 3;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const bool right = x >= 2, bottom = y >= 2;
            const glm::ivec3 c = !bottom ? (right ? glm::ivec3(0, 255, 0) : glm::ivec3(255, 0, 0))
                                         : (right ? glm::ivec3(255) : glm::ivec3(0, 0, 255));
            for (int k = 0; k < 3; ++k) image.pixels.push_back(std::uint16_t(c[k] * 257));
        }
    return encodePng(image, 8);
}

glm::ivec3 texelAt(const GltfImage& image, glm::vec2 uv) {
    const int x = int(uv.x * float(image.width)), y = int(uv.y * float(image.height));
    const std::uint8_t* p = &image.rgba[std::size_t(y * image.width + x) * 4];
    return {p[0], p[1], p[2]};
}

TEST(GltfFile, TextureUvOriginIsTheImagesTopLeft) {
    GltfBuilder b;
    const std::vector<std::uint8_t> png = quadrantPng();
    b.json["images"] = {{{"bufferView", b.addView(png)}, {"mimeType", "image/png"}}};
    b.json["textures"] = {{{"source", 0}}};
    b.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}},
                           {{"normalTexture", {{"index", 0}, {"scale", 0.5}}}}};
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addPositions(kTriangle)}})}});
    const GltfAsset asset = load(b, true);
    ASSERT_EQ(asset.images.size(), 1u);
    const GltfImage& image = asset.images[0];
    ASSERT_EQ(image.width, 4);
    EXPECT_EQ(texelAt(image, {0.1f, 0.1f}), glm::ivec3(255, 0, 0));
    EXPECT_EQ(texelAt(image, {0.9f, 0.1f}), glm::ivec3(0, 255, 0));
    EXPECT_EQ(texelAt(image, {0.1f, 0.9f}), glm::ivec3(0, 0, 255));
    EXPECT_TRUE(image.srgb) << "a base colour texture is sRGB";
    ASSERT_EQ(asset.warnings.size(), 1u) << "also used as a normal map, which is linear";
    EXPECT_NE(asset.warnings[0].find("images[0]"), std::string::npos) << asset.warnings[0];
}

TEST(GltfFile, MaterialsKeepFactorsModesAndTransforms) {
    GltfBuilder b;
    b.json["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9985}, {"wrapS", 33071}, {"wrapT", 33648}}};
    b.json["textures"] = {{{"sampler", 0}}};
    b.json["extensionsUsed"] = {"KHR_materials_unlit", "KHR_texture_transform"};
    b.json["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 0.25, 1, 0.75}},
           {"metallicFactor", 0.0},
           {"roughnessFactor", 0.3},
           {"baseColorTexture",
            {{"index", 0},
             {"extensions",
              {{"KHR_texture_transform",
                {{"offset", {0.5, 0}}, {"rotation", 0.25}, {"scale", {2, 3}}, {"texCoord", 1}}}}}}}}},
         {"emissiveFactor", {1, 0.5, 0}},
         {"alphaMode", "MASK"},
         {"alphaCutoff", 0.3},
         {"doubleSided", true},
         {"extensions", {{"KHR_materials_unlit", json::object()}}}}};
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addPositions(kTriangle)}})}});
    b.json["meshes"][0]["primitives"][0]["material"] = 0;
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.materials.size(), 1u);
    const GltfMaterial& m = asset.materials[0];
    EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
    EXPECT_FLOAT_EQ(m.metallicFactor, 0.0f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 0.3f);
    EXPECT_EQ(m.baseColorTexture.texture, 0);
    EXPECT_EQ(m.baseColorTexture.texCoord, 1) << "KHR_texture_transform's texCoord replaces the material's";
    EXPECT_EQ(m.baseColorTexture.offset, glm::vec2(0.5f, 0.0f));
    EXPECT_FLOAT_EQ(m.baseColorTexture.rotation, 0.25f);
    EXPECT_EQ(m.baseColorTexture.scale, glm::vec2(2.0f, 3.0f));
    EXPECT_EQ(m.emissiveFactor, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_EQ(m.alphaMode, GltfAlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.3f);
    EXPECT_TRUE(m.doubleSided);
    EXPECT_TRUE(m.unlit);
    EXPECT_EQ(asset.meshes[0].primitives[0].material, 0);
    const GltfSampler& s = asset.textures.at(0).sampler;
    EXPECT_EQ(s.magFilter, GltfFilter::Nearest);
    EXPECT_EQ(s.minFilter, GltfFilter::LinearMipmapNearest);
    EXPECT_EQ(s.wrapS, GltfWrap::ClampToEdge);
    EXPECT_EQ(s.wrapT, GltfWrap::MirroredRepeat);
}

TEST(GltfFile, FirstPerspectiveCameraIsFoundAndOrthographicSkipped) {
    GltfBuilder b;
    b.json["cameras"] = {
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}},
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.05}}}}};
    b.addRootNode({{"camera", 0}});
    b.addRootNode({{"children", {b.addNode({{"camera", 1}, {"translation", {0, 1, 5}}})}}, {"translation", {2, 0, 0}}});
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.cameras.size(), 1u);
    EXPECT_EQ(asset.cameras[0].camera, 1);
    EXPECT_FLOAT_EQ(asset.cameras[0].yfovRad, 0.9f);
    expectNear(glm::vec3(asset.cameras[0].world[3]), {2, 1, 5});
    ASSERT_EQ(asset.warnings.size(), 1u);
    EXPECT_NE(asset.warnings[0].find("orthographic"), std::string::npos) << asset.warnings[0];
}

TEST(GltfFile, LightsArePlacedAndAimedByTheirNodes) {
    GltfBuilder b;
    b.json["extensionsUsed"] = {"KHR_lights_punctual"};
    b.json["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "directional"}, {"color", {1, 0.5, 0.25}}, {"intensity", 3}},
        {{"type", "spot"}, {"range", 20}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}},
        {{"type", "point"}}};
    const float h = std::sqrt(0.5f); // -90 degrees about +X turns -Z (the light's way) to -Y
    b.addRootNode({{"rotation", {-h, 0, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    b.addRootNode({{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.addRootNode({{"translation", {0, 4, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.lights.size(), 3u);
    EXPECT_EQ(asset.lights[0].type, GltfLightType::Directional);
    expectNear(asset.lights[0].direction, {0, -1, 0});
    EXPECT_EQ(asset.lights[0].color, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(asset.lights[0].intensity, 3.0f);
    EXPECT_EQ(asset.lights[1].type, GltfLightType::Spot);
    expectNear(asset.lights[1].position, {1, 2, 3});
    expectNear(asset.lights[1].direction, {0, 0, -1});
    EXPECT_FLOAT_EQ(asset.lights[1].range, 20.0f);
    EXPECT_FLOAT_EQ(asset.lights[1].innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(asset.lights[1].outerConeAngle, 0.5f);
    EXPECT_EQ(asset.lights[2].type, GltfLightType::Point);
    expectNear(asset.lights[2].position, {0, 4, 0});
}

TEST(GltfFile, SkinsAnimationsAndMorphTargetsAreNamedInOneWarning) {
    GltfBuilder b;
    const int positions = b.addPositions(kTriangle);
    const int mesh = b.addMesh({{"POSITION", positions}});
    b.json["meshes"][mesh]["primitives"][0]["targets"] = {{{"POSITION", positions}}};
    const int times = b.addAccessor(std::vector<float>{0, 1}, "SCALAR", kGlFloat);
    const int moves = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0}, "VEC3", kGlFloat);
    const int node = b.addRootNode({{"mesh", mesh}});
    b.json["skins"] = {{{"joints", {node}}}};
    json animation;
    animation["samplers"] = json::array({{{"input", times}, {"output", moves}}});
    animation["channels"] = json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}});
    b.json["animations"] = json::array({animation});
    const GltfAsset asset = load(b);
    ASSERT_EQ(asset.warnings.size(), 1u);
    EXPECT_EQ(asset.warnings[0], "ignored: 1 skin, 1 animation, 1 primitive's morph targets");
    EXPECT_EQ(asset.instances.size(), 1u) << "the mesh itself is still placed";
}

TEST(GltfFile, ExternalBufferBesideTheFileIsRead) {
    GltfBuilder b;
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addPositions(kTriangle)}})}});
    test::TempDir dir;
    b.write(dir.file("scene.gltf"), false, "my%20data.bin"); // a %-escape, as exporters write spaces
    std::filesystem::rename(dir.file("my%20data.bin"), dir.file("my data.bin"));
    Result<GltfAsset> asset = loadGltf(dir.file("scene.gltf"));
    ASSERT_TRUE(asset.ok()) << asset.error().message;
    EXPECT_EQ(asset->meshes.at(0).primitives.at(0).positions.size(), 3u);
}

} // namespace
} // namespace dimple
