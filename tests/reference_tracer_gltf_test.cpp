// The reference tracer's glTF models: the same pixels as the built-in
// shapes where they are the same surface, the exact colours of unlit
// materials, the glTF BRDF worked by hand, and glTF's face culling. Every
// file is made here (support/gltf_models.h) and read by dimple's loader.

#include "core/color.h"
#include "scene/png_image.h"
#include "support/gltf_models.h"
#include "support/image_compare.h"
#include "support/reference_tracer.h"
#include "support/scene_builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace dimple::test {
namespace {

using json = nlohmann::json;

const glm::vec3 kSky{0.3f, 0.6f, 0.9f};

glm::u8vec3 bytes(glm::vec3 srgb) { return glm::u8vec3(glm::round(255.0f * glm::clamp(srgb, 0.0f, 1.0f))); }
glm::vec3 code(int r, int g, int b) { return glm::vec3(r, g, b) / 255.0f; }

// A constant sky, the ball out of view, the camera on +Z looking at the origin.
Scene skyScene(glm::vec3 camera = {0.0f, 0.0f, 4.0f}) {
    Scene scene;
    scene.camera = {camera, {0.0f, 0.0f, 0.0f}, 50.0f};
    scene.sky = {kSky, kSky};
    scene.mirrors[0].center = {0.0f, -100.0f, 0.0f};
    return scene;
}

Scene withModel(Scene scene, const GltfBuilder& b, Object placed = modelObject(0, {})) {
    scene.models.push_back({"built.glb", loadBuilt(b)});
    scene.objects.push_back(placed);
    return scene;
}

// The triangle (-1,-1,0), (1,-1,0), (0,1,0): counter-clockwise, so its front, seen from +Z.
int addTriangle(GltfBuilder& b, int material, const json& extraAttributes = json::object()) {
    json attributes = extraAttributes;
    attributes["POSITION"] = b.addPositions({-1, -1, 0, 1, -1, 0, 0, 1, 0});
    const int mesh = b.addMesh(attributes);
    b.json["meshes"][std::size_t(mesh)]["primitives"][0]["material"] = material;
    return mesh;
}

// Failure messages name the data-table row rather than dumping its bytes.
template <typename Case>
requires requires(const Case& c) { std::string(c.name); }
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

int centre(int size) { return size / 2; } // odd sizes: the middle pixel's ray is the camera's axis
std::size_t index(const ReferenceFrame& f, int x, int y) { return std::size_t(y) * std::size_t(f.image.width) + x; }

// ---- the same surface as a built-in shape traces the same ----

struct BoxCase {
    const char* name;
    // The glTF's nodes and the object placing it, and the built-in box they must make.
    void (*addNodes)(GltfBuilder& b, int mesh);
    Object placed;
    glm::vec3 boxCenter, boxSize;
};

void nodeHierarchy(GltfBuilder& b, int mesh) {
    // Child: scale (0.4, 0.8, 0.6), then +0.3 along x, as a column-major matrix.
    const int child = b.addNode({{"mesh", mesh}, {"matrix", {0.4, 0, 0, 0, 0, 0.8, 0, 0, 0, 0, 0.6, 0, 0.3, 0, 0, 1}}});
    // Parent: 90 degrees about +Y as a quaternion, which takes x to -z and z to x, then a move.
    const double h = std::sqrt(0.5);
    b.addRootNode({{"translation", {0.5, 0.6, -0.5}}, {"rotation", {0, h, 0, h}}, {"children", {child}}});
}

void oneNode(GltfBuilder& b, int mesh) { b.addRootNode({{"mesh", mesh}}); }

const BoxCase kBoxCases[] = {
    // Extents (0.4, 0.8, 0.6) at (0.3, 0, 0), turned: (0.6, 0.8, 0.4) at (0, 0, -0.3), then moved.
    {"PlacedByTheFilesNodes", nodeHierarchy, modelObject(0, {}), {0.5f, 0.6f, -0.8f}, {0.6f, 0.8f, 0.4f}},
    // Scaled, turned 90 degrees about Y (x extents become z), moved to the centre.
    {"PlacedByTheObject",
     oneNode,
     modelObject(0, {-0.4f, 0.7f, 0.3f}, {0, 90, 0}, {0.5f, 0.9f, 0.3f}),
     {-0.4f, 0.7f, 0.3f},
     {0.3f, 0.9f, 0.5f}},
};

class ReferenceTracerGltfBox : public testing::TestWithParam<BoxCase> {};

TEST_P(ReferenceTracerGltfBox, TracesAsTheBuiltInBox) {
    const BoxCase& c = GetParam();
    const glm::vec3 color = code(200, 60, 90);
    Scene scene = skyScene({1.6f, 1.5f, 2.6f});
    scene.camera.target = {0.0f, 0.6f, -0.3f};
    // In view behind the boxes, so its reflection of the box is compared too.
    scene.mirrors[0].center = {-0.9f, 1.1f, -1.8f};
    scene.mirrors[0].radius = 0.8f;

    GltfBuilder b;
    c.addNodes(b, addMesh(b, makeBox(), addUnlitMaterial(b, color)));
    const ReferenceFrame gltf = traceReference(withModel(scene, b, c.placed), 160, 120, 0.0);
    scene.objects = {unlitBox(c.boxCenter, c.boxSize, color)};
    const ReferenceFrame builtIn = traceReference(scene, 160, 120, 0.0);

    EXPECT_EQ(differingBytes(gltf.image, builtIn.image), 0u);
    EXPECT_EQ(gltf.objectId, builtIn.objectId);
    EXPECT_EQ(gltf.ballMask, builtIn.ballMask);
    int seen = 0, reflected = 0;
    for (std::size_t i = 0; i < gltf.objectId.size(); ++i)
        (gltf.ballMask[i] ? reflected : seen) += gltf.objectId[i] == 0;
    EXPECT_GT(seen, 400) << "the box must fill a fair part of the view";
    EXPECT_GT(reflected, 10) << "and show in the ball";
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerGltfBox, testing::ValuesIn(kBoxCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ReferenceTracerGltf, ManyTrianglesMatchTheAnalyticSphere) {
    const glm::vec3 color = code(40, 170, 90);
    const Scene scene = skyScene();
    GltfBuilder b;
    oneNode(b, addMesh(b, makeUvSphere(128, 64), addUnlitMaterial(b, color))); // 16384 triangles
    const ReferenceFrame gltf =
        traceReference(withModel(scene, b, modelObject(0, {0.2f, 0.1f, 0.0f}, {}, glm::vec3(0.8f))), 201, 151, 0.0);
    Scene analytic = scene;
    analytic.objects = {unlitSphere({0.2f, 0.1f, 0.0f}, 0.8f, color)};
    const ReferenceFrame sphere = traceReference(analytic, 201, 151, 0.0);

    // The polygon dips inside the sphere by 0.0024 of the radius (mesh_bvh_test's chordal error),
    // a tenth of a pixel here: only pixels at the silhouette may differ.
    std::vector<std::uint8_t> inside(sphere.objectId.size());
    for (std::size_t i = 0; i < inside.size(); ++i) inside[i] = sphere.objectId[i] == 0;
    const std::vector<std::uint8_t> surelyIn = erode(inside, 201, 151, 1),
                                    surelyOut = erode(invert(inside), 201, 151, 1);
    int compared = 0;
    for (std::size_t i = 0; i < inside.size(); ++i) {
        if (!surelyIn[i] && !surelyOut[i]) continue;
        ++compared;
        ASSERT_EQ(gltf.objectId[i], sphere.objectId[i]) << "pixel " << i;
        ASSERT_EQ(gltf.image.rgb[3 * i], sphere.image.rgb[3 * i]) << "pixel " << i;
    }
    EXPECT_GT(compared, 201 * 151 * 9 / 10);
}

TEST(ReferenceTracerGltf, OrbitMovesTheModel) {
    // Seen from straight above (the screen's top towards -Z), an orbit about +Y starting at +X.
    Scene scene = skyScene({0.0f, 10.0f, 0.0f});
    GltfBuilder b;
    oneNode(b, addMesh(b, makeBox(), addUnlitMaterial(b, code(220, 200, 40))));
    Object moon = modelObject(0, {2.0f, 0.5f, 0.0f}, {}, glm::vec3(0.6f));
    moon.orbit = Orbit{{0.0f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 8.0f};
    scene = withModel(scene, b, moon);
    // The box's top at y = 0.8 is 9.2 m below the camera; 50 of the 101 pixels span 9.2 tan 25 degrees.
    const double pixelsPerMetre = 50.5 / (9.2 * std::tan(glm::radians(25.0)));
    const struct {
        double timeS;
        glm::dvec2 expected; // x, z worked by hand: counter-clockwise seen from above
    } cases[] = {{0.0, {2, 0}}, {2.0, {0, -2}}, {4.0, {-2, 0}}};
    for (const auto& c : cases) {
        const ReferenceFrame frame = traceReference(scene, 101, 101, c.timeS);
        glm::dvec2 sum(0.0);
        int count = 0;
        for (int y = 0; y < 101; ++y)
            for (int x = 0; x < 101; ++x)
                if (frame.objectId[index(frame, x, y)] == 0) sum += glm::dvec2(x + 0.5, y + 0.5), ++count;
        ASSERT_GT(count, 0) << "t = " << c.timeS;
        const glm::dvec2 want = 50.5 + pixelsPerMetre * c.expected; // image x along +X, image y along +Z
        // The centroid of a box seen slightly off its axis: within a pixel of its top's centre.
        EXPECT_NEAR(sum.x / count, want.x, 1.0) << "t = " << c.timeS;
        EXPECT_NEAR(sum.y / count, want.y, 1.0) << "t = " << c.timeS;
    }
}

// ---- unlit: exactly the base colour ----

struct UnlitCase {
    const char* name;
    glm::vec3 factor;      // sRGB codes, made linear for the file
    glm::vec3 vertexColor; // likewise; COLOR_0 of every corner
    glm::vec3 texel;       // sRGB codes of a 2x2 texture of one colour; white: no texture
    glm::vec3 expected;
};

const UnlitCase kUnlitCases[] = {
    {"BaseColourFactor", code(200, 40, 90), glm::vec3(1), glm::vec3(1), code(200, 40, 90)},
    // Linear products: a white factor and white texels leave the other colour as it is.
    {"TimesVertexColour", glm::vec3(1), code(30, 160, 220), glm::vec3(1), code(30, 160, 220)},
    {"TimesTexture", glm::vec3(1), glm::vec3(1), code(90, 200, 30), code(90, 200, 30)},
};

class ReferenceTracerGltfUnlit : public testing::TestWithParam<UnlitCase> {};

TEST_P(ReferenceTracerGltfUnlit, TriangleShowsItsExactColour) {
    const UnlitCase& c = GetParam();
    GltfBuilder b;
    const int material = addUnlitMaterial(b, c.factor);
    json attributes = json::object();
    const glm::vec3 v = srgbToLinear(c.vertexColor);
    attributes["COLOR_0"] =
        b.addAccessor(std::vector<float>{v.r, v.g, v.b, v.r, v.g, v.b, v.r, v.g, v.b}, "VEC3", kGlFloat);
    if (c.texel != glm::vec3(1)) {
        attributes["TEXCOORD_0"] = b.addAccessor(std::vector<float>{0, 1, 1, 1, 0.5f, 0}, "VEC2", kGlFloat);
        Image16 image{2, 2, 3};
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 3; ++k) image.pixels.push_back(std::uint16_t(std::lround(c.texel[k] * 255.0f) * 257));
        b.json["images"] = {{{"bufferView", b.addView(encodePng(image, 8))}, {"mimeType", "image/png"}}};
        b.json["textures"] = {{{"source", 0}}};
        b.json["materials"][std::size_t(material)]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    }
    oneNode(b, addTriangle(b, material, attributes));
    const ReferenceFrame frame = traceReference(withModel(skyScene(), b), 33, 33, 0.0);
    EXPECT_EQ(frame.image.at(centre(33), centre(33)), bytes(c.expected));
    EXPECT_EQ(frame.objectId[index(frame, centre(33), centre(33))], 0);
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerGltfUnlit, testing::ValuesIn(kUnlitCases),
                         [](const auto& info) { return std::string(info.param.name); });

// 4x4: red top left, green top right, blue bottom left, white bottom right.
const glm::ivec3 kQuadrant[4] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};

Scene quadrantSquare(const json& textureTransform) {
    Image16 image;
    image.width = image.height = 4, image.channels = 3;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            for (int k = 0; k < 3; ++k) image.pixels.push_back(std::uint16_t(kQuadrant[(y / 2) * 2 + x / 2][k] * 257));
    GltfBuilder b;
    const int material = addUnlitMaterial(b, glm::vec3(1));
    // NEAREST: no blending across the quadrants.
    oneNode(b, addTexturedSquare(b, material, image, {{"magFilter", 9728}, {"minFilter", 9728}}));
    if (!textureTransform.is_null()) addTextureTransform(b, material, textureTransform);
    return withModel(skyScene(), b);
}

// The square reaches 11 pixels out from the centre pixel (20, 20) of 41: these are 8 out, one per quadrant.
const glm::ivec2 kQuadrantPixel[4] = {{12, 12}, {28, 12}, {12, 28}, {28, 28}};

TEST(ReferenceTracerGltf, TextureUvOriginIsTheImagesTopLeft) {
    const ReferenceFrame frame = traceReference(quadrantSquare(nullptr), 41, 41, 0.0);
    for (int q = 0; q < 4; ++q)
        EXPECT_EQ(glm::ivec3(frame.image.at(kQuadrantPixel[q].x, kQuadrantPixel[q].y)), kQuadrant[q])
            << "quadrant " << q;
}

TEST(ReferenceTracerGltf, TextureTransformFollowsTheExtensionsExample) {
    // KHR_texture_transform's README: this "utilizes only the lower left quadrant of the source image,
    // rotated clockwise 90 degrees". Turned the other way, the UVs leave the image and wrap to the green.
    const json transform = {{"offset", {0, 1}}, {"rotation", 1.57079632679}, {"scale", {0.5, 0.5}}};
    const ReferenceFrame frame = traceReference(quadrantSquare(transform), 41, 41, 0.0);
    for (int q = 0; q < 4; ++q)
        EXPECT_EQ(glm::ivec3(frame.image.at(kQuadrantPixel[q].x, kQuadrantPixel[q].y)), kQuadrant[2]) << "at " << q;
}

TEST(ReferenceTracerGltf, MaskLetsRaysThroughBelowTheCutoff) {
    // A 2x1 texture: opaque red on the left, green of alpha 40/255 on the right, under a cutoff of 0.5.
    Image16 image;
    image.width = 2, image.height = 1, image.channels = 4;
    for (int c : {255, 0, 0, 255, 0, 255, 0, 40}) image.pixels.push_back(std::uint16_t(c * 257));
    GltfBuilder b;
    const int material = addUnlitMaterial(b, glm::vec3(1));
    b.json["materials"][std::size_t(material)]["alphaMode"] = "MASK";
    oneNode(b, addTexturedSquare(b, material, image, {{"magFilter", 9728}})); // NEAREST: the halves do not blend
    Scene scene = withModel(skyScene(), b);
    const glm::vec3 behind = code(20, 40, 200);
    scene.objects.push_back(unlitBox({0, 0, -1}, {4, 4, 0.2f}, behind));
    const ReferenceFrame frame = traceReference(scene, 41, 41, 0.0);
    EXPECT_EQ(frame.image.at(14, 20), glm::u8vec3(255, 0, 0));
    EXPECT_EQ(frame.objectId[index(frame, 14, 20)], 0);
    EXPECT_EQ(frame.image.at(26, 20), bytes(behind)) << "the cut-out shows what is behind it";
    EXPECT_EQ(frame.objectId[index(frame, 26, 20)], 1);
}

// ---- lit: the glTF BRDF, worked by hand ----

// With n = l = v = h: D = 1 / (pi alpha^2), the height-correlated
// visibility is 1 / 4 whatever alpha, and Schlick's F is f0 = mix(0.04, c, m).
// pi * BRDF = (1 - f0) (1 - m) c + f0 s, s = pi D V = 1 / (4 alpha^2).
glm::vec3 headOnPiBrdf(glm::vec3 c, float metallic, float roughness) {
    const float alpha = roughness * roughness, s = 1.0f / (4.0f * alpha * alpha);
    const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), c, metallic);
    return (1.0f - f0) * (1.0f - metallic) * c + f0 * s;
}

struct LitCase {
    const char* name;
    float metallic, roughness;
    glm::vec3 lightDirection;
    float nl;
    glm::vec3 piBrdf;
};

const glm::vec3 kBase{0.6f, 0.3f, 0.15f}; // linear, as the file holds it
const float kSin60 = std::sqrt(3.0f) / 2.0f;
// At 60 degrees with alpha = 1: D = 1 / pi whatever n.h, the visibility is
// 0.5 / (n.l + n.v) = 1 / 3, and v.h = cos 30 degrees.
const float kFresnel60 = 0.04f + 0.96f * std::pow(1.0f - kSin60, 5.0f);

const LitCase kLitCases[] = {
    {"RoughDielectricHeadOn", 0.0f, 1.0f, {0, 0, -1}, 1.0f, headOnPiBrdf(kBase, 0.0f, 1.0f)},
    {"RoughMetalHeadOn", 1.0f, 1.0f, {0, 0, -1}, 1.0f, headOnPiBrdf(kBase, 1.0f, 1.0f)},
    {"HalfMetalSmootherHeadOn", 0.5f, 0.8f, {0, 0, -1}, 1.0f, headOnPiBrdf(kBase, 0.5f, 0.8f)},
    {"RoughDielectricLightAt60Degrees",
     0.0f,
     1.0f,
     {0, -kSin60, -0.5f},
     0.5f,
     (1.0f - kFresnel60) * kBase + glm::vec3(kFresnel60 / 3.0f)},
    {"LightBehindTheFace", 0.0f, 1.0f, {0, 0, 1}, 0.0f, glm::vec3(0)},
};

class ReferenceTracerGltfLit : public testing::TestWithParam<LitCase> {};

TEST_P(ReferenceTracerGltfLit, FollowsTheGltfBrdf) {
    const LitCase& c = GetParam();
    GltfBuilder b;
    oneNode(b, addTriangle(b, addPbrMaterial(b, kBase, c.metallic, c.roughness)));
    Scene scene = skyScene();
    scene.lights = {{LightType::Directional, c.lightDirection, {1.0f, 1.0f, 1.0f}, 0.8f}};
    scene.ambient = 0.2f;
    const ReferenceFrame frame = traceReference(withModel(scene, b), 33, 33, 0.0);
    // Ambient lights the diffuse colour, which metal has none of.
    const glm::vec3 lin = scene.ambient * (1.0f - c.metallic) * kBase + 0.8f * c.nl * c.piBrdf;
    const glm::ivec3 want(bytes(linearToSrgb(glm::clamp(lin, 0.0f, 1.0f))));
    const glm::ivec3 got(frame.image.at(centre(33), centre(33)));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1) << "channel " << i << ": float vs double rounding";
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerGltfLit, testing::ValuesIn(kLitCases),
                         [](const auto& info) { return std::string(info.param.name); });

// ---- which faces are seen ----

struct FacingCase {
    const char* name;
    bool doubleSided;
    glm::vec3 nodeScale;
    float cameraZ;
    bool seen;
};

const FacingCase kFacingCases[] = {
    {"FrontIsSeen", false, {1, 1, 1}, 4.0f, true},
    {"BackIsCulled", false, {1, 1, 1}, -4.0f, false},
    {"DoubleSidedBackIsSeen", true, {1, 1, 1}, -4.0f, true},
    // Mirrored through its own plane, the triangle keeps its corners, but
    // glTF makes its clockwise side the front: the file's front is now the back.
    {"MirroredNodeFrontIsCulled", false, {1, 1, -1}, 4.0f, false},
    {"MirroredNodeBackIsSeen", false, {1, 1, -1}, -4.0f, true},
};

class ReferenceTracerGltfFacing : public testing::TestWithParam<FacingCase> {};

TEST_P(ReferenceTracerGltfFacing, FollowsGltfCulling) {
    const FacingCase& c = GetParam();
    GltfBuilder b;
    const glm::vec3 white(1.0f);
    const int mesh = addTriangle(b, addPbrMaterial(b, white, 0.0f, 1.0f, c.doubleSided));
    b.addRootNode({{"mesh", mesh}, {"scale", {c.nodeScale.x, c.nodeScale.y, c.nodeScale.z}}});
    Scene scene = skyScene({0.0f, 0.0f, c.cameraZ});
    // Shining at the camera's side of the triangle: seen, it is lit as the face the camera sees.
    scene.lights = {{LightType::Directional, {0.0f, 0.0f, -c.cameraZ}, {1.0f, 1.0f, 1.0f}, 0.5f}};
    scene.ambient = 0.2f;
    const ReferenceFrame frame = traceReference(withModel(scene, b), 33, 33, 0.0);
    const glm::u8vec3 got = frame.image.at(centre(33), centre(33));
    if (!c.seen) {
        EXPECT_EQ(frame.objectId[index(frame, centre(33), centre(33))], -1);
        EXPECT_EQ(got, bytes(kSky));
        return;
    }
    EXPECT_EQ(frame.objectId[index(frame, centre(33), centre(33))], 0);
    // Lit head on: the normal was turned to the viewer (a reversed one would leave ambient only).
    const glm::ivec3 want(bytes(linearToSrgb(scene.ambient * white + 0.5f * headOnPiBrdf(white, 0.0f, 1.0f))));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(int(got[i]), want[i], 1) << "channel " << i;
}

INSTANTIATE_TEST_SUITE_P(Cases, ReferenceTracerGltfFacing, testing::ValuesIn(kFacingCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ReferenceTracerGltf, MirroredBoxIsNotInsideOut) {
    // A lit, single-sided cube seen across a corner: mirrored through x it fills the same space, and
    // must look the same. Inside out, the far faces would show, lit from behind.
    Scene scene = skyScene({2.0f, 1.5f, 3.0f});
    scene.lights = {{LightType::Directional, {-0.3f, -1.0f, -0.6f}, {1.0f, 1.0f, 1.0f}, 0.8f}};
    const auto trace = [&](float sx) {
        GltfBuilder b;
        b.addRootNode({{"mesh", addMesh(b, makeBox(), addPbrMaterial(b, {0.5f, 0.4f, 0.3f}, 0.0f, 1.0f))},
                       {"scale", {sx, 1, 1}}});
        return traceReference(withModel(scene, b), 96, 72, 0.0);
    };
    const ReferenceFrame plain = trace(1.0f), mirrored = trace(-1.0f);
    EXPECT_EQ(mirrored.objectId, plain.objectId);
    for (std::size_t i = 0; i < plain.image.rgb.size(); ++i)
        ASSERT_NEAR(int(mirrored.image.rgb[i]), int(plain.image.rgb[i]), 1) << "byte " << i;
}

} // namespace
} // namespace dimple::test
