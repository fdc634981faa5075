// glTF models as a person would check them on screen: a glTF cube is the
// scene file's box, in the view and in the mirror, however it is placed;
// textures are the right way up and sRGB; mirrored nodes are not inside
// out; MASK cuts where the file says; a primitive without normals is lit
// face by face; nodes sharing a mesh cost one draw. Every file is built here
// (support/gltf_builder.h) and decoded as dimple decodes any GLB.

#include "core/color.h"
#include "gl/gl_fixture.h"
#include "scene/gltf_file.h"
#include "scene/png_image.h"
#include "support/gltf_builder.h"
#include "support/scene_builders.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <memory>

namespace dimple::test {
namespace {

using json = nlohmann::json;

std::shared_ptr<const GltfAsset> decoded(const GltfBuilder& b) {
    const std::vector<std::uint8_t> glb = b.glb();
    Result<GltfAsset> asset = decodeGltf(glb, GltfFormat::Binary, "test.glb", "");
    EXPECT_TRUE(asset.ok()) << (asset ? "" : asset.error().message);
    return std::make_shared<const GltfAsset>(asset ? std::move(*asset) : GltfAsset{});
}

// A unit cube about the origin, four vertices a face, each face its own
// colour (COLOR_0) so that which face shows can be told apart.
struct CubeArrays {
    std::vector<float> positions, normals, colors;
    std::vector<std::uint16_t> indices;
};

// Faces by their normal, each with two axes u, v where u x v = n, so the
// corners (-,-) (+,-) (+,+) (-,+) run counter-clockwise seen from outside.
struct CubeFace {
    glm::vec3 n, u, v, color;
};
constexpr CubeFace kFaces[] = {
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}},
    {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}, {1, 1, 0}},
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 0, 1}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}, {0, 1, 1}}};

CubeArrays cubeArrays() {
    CubeArrays c;
    for (const CubeFace& f : kFaces) {
        const auto first = std::uint16_t(c.positions.size() / 3);
        for (const glm::vec2 s : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            const glm::vec3 p = 0.5f * (f.n + s.x * f.u + s.y * f.v);
            c.positions.insert(c.positions.end(), {p.x, p.y, p.z});
            c.normals.insert(c.normals.end(), {f.n.x, f.n.y, f.n.z});
            c.colors.insert(c.colors.end(), {f.color.r, f.color.g, f.color.b, 1.0f});
        }
        for (int i : {0, 1, 2, 0, 2, 3}) c.indices.push_back(std::uint16_t(first + i));
    }
    return c;
}

json unlitMaterial(glm::vec3 linear) {
    return {{"pbrMetallicRoughness", {{"baseColorFactor", {linear.r, linear.g, linear.b, 1.0}}}},
            {"extensions", {{"KHR_materials_unlit", json::object()}}}};
}

// The cube as a mesh with material 0; with face colours when asked.
int addCube(GltfBuilder& b, bool faceColors) {
    const CubeArrays c = cubeArrays();
    json attributes = {{"POSITION", b.addPositions(c.positions)},
                       {"NORMAL", b.addAccessor(c.normals, "VEC3", kGlFloat)}};
    if (faceColors) attributes["COLOR_0"] = b.addAccessor(c.colors, "VEC4", kGlFloat);
    const int mesh = b.addMesh(attributes, b.addAccessor(c.indices, "SCALAR", kGlUnsignedShort));
    b.json["meshes"][std::size_t(mesh)]["primitives"][0]["material"] = 0;
    return mesh;
}

void useUnlit(GltfBuilder& b) { b.json["extensionsUsed"] = {"KHR_materials_unlit"}; }

Scene emptyScene() {
    Scene scene;
    scene.sky.top = scene.sky.bottom = glm::vec3(0.5f);
    scene.objects.clear();
    return scene;
}

Scene withModel(Scene scene, std::shared_ptr<const GltfAsset> asset, const Object& object) {
    scene.models.push_back({"test.glb", std::move(asset)});
    scene.objects.push_back(object);
    return scene;
}

int pixelsOf(const RgbImage& image, glm::vec3 color) {
    const glm::ivec3 want = glm::ivec3(glm::round(color * 255.0f));
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            n += glm::all(glm::lessThanEqual(glm::abs(glm::ivec3(image.at(x, y)) - want), glm::ivec3(1)));
    return n;
}

// Pixels whose colour differs by more than 8-bit rounding.
int differingPixels(const RgbImage& a, const RgbImage& b) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            n += glm::any(glm::greaterThan(glm::abs(glm::ivec3(a.at(x, y)) - glm::ivec3(b.at(x, y))), glm::ivec3(1)));
    return n;
}

// --- A glTF cube is the built-in box ---------------------------------------

constexpr glm::vec3 kBoxColor{0.9f, 0.45f, 0.1f};
constexpr glm::vec3 kBoxSize{0.9f, 1.3f, 0.6f}; // unequal, so a turned or mis-scaled cube shows

struct BoxCase {
    const char* name;
    glm::vec3 center;
    float scale;   // of kBoxSize
    bool inMirror; // behind the camera, seen only in the ball
};

class GltfBoxMatchesBuiltInBox : public GlTest, public ::testing::WithParamInterface<BoxCase> {
protected:
    Scene base() const {
        Scene scene = emptyScene();
        scene.camera = {{0, 1, 3}, {0, 1, 0}, 60};
        if (!GetParam().inMirror) scene.mirrors[0].center = {0, -50, 0}; // out of sight
        return scene;
    }
    RgbImage builtIn() const {
        Scene scene = base();
        scene.objects.push_back(unlitBox(GetParam().center, size(), kBoxColor));
        return renderFrame(scene, request());
    }
    glm::vec3 size() const { return kBoxSize * GetParam().scale; }
    FrameRequest request() const { return FrameRequest{{640, 360}}; }

    // Same pixels but for silhouette pixels whose centres fall either side of
    // an edge computed through other float products: at most one pixel in
    // ten of the box's, a thin band of its outline at these sizes. A box
    // misplaced, turned or mis-scaled by a fraction of its size differs by
    // whole faces' worth.
    void expectSame(const RgbImage& model, const RgbImage& box) const {
        const int boxPixels = pixelsOf(box, kBoxColor);
        ASSERT_GT(boxPixels, GetParam().inMirror ? 500 : 5000) << "the box is not where the test means it to be";
        EXPECT_NEAR(pixelsOf(model, kBoxColor), boxPixels, boxPixels / 10);
        EXPECT_LE(differingPixels(model, box), boxPixels / 10);
    }
};

// The placement in the file: a parent with translation, rotation (a
// quaternion) and no scale; a child with a matrix that turns back and
// scales. Only the right order of all three gives the box.
TEST_P(GltfBoxMatchesBuiltInBox, PlacedByTheNodeHierarchy) {
    GltfBuilder b;
    useUnlit(b);
    b.json["materials"] = {unlitMaterial(srgbToLinear(kBoxColor))};
    const int mesh = addCube(b, false);
    const glm::quat turn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    const glm::mat4 back = glm::scale(glm::mat4_cast(glm::inverse(turn)), size());
    json matrix = json::array();
    for (int i = 0; i < 16; ++i) matrix.push_back(glm::value_ptr(back)[i]);
    const int child = b.addNode({{"mesh", mesh}, {"matrix", matrix}});
    const glm::vec3 c = GetParam().center;
    b.addRootNode(
        {{"translation", {c.x, c.y, c.z}}, {"rotation", {turn.x, turn.y, turn.z, turn.w}}, {"children", {child}}});
    const RgbImage model = renderFrame(withModel(base(), decoded(b), modelObject(0)), request());
    expectSame(model, builtIn());
}

// The placement on the object: rotation_deg turns the cube a quarter about
// Y after scale, so x and z scales swap places.
TEST_P(GltfBoxMatchesBuiltInBox, PlacedByTheObject) {
    GltfBuilder b;
    useUnlit(b);
    b.json["materials"] = {unlitMaterial(srgbToLinear(kBoxColor))};
    b.addRootNode({{"mesh", addCube(b, false)}});
    Object o = modelObject(0);
    o.center = GetParam().center;
    o.rotationDeg = {0, 90, 0};
    o.scale = {size().z, size().y, size().x};
    const RgbImage model = renderFrame(withModel(base(), decoded(b), o), request());
    expectSame(model, builtIn());
}

INSTANTIATE_TEST_SUITE_P(Views, GltfBoxMatchesBuiltInBox,
                         ::testing::Values(BoxCase{"in_view", {-1.2f, 1.3f, 0.5f}, 1.0f, false},
                                           BoxCase{"in_mirror", {0.6f, 1.3f, 8.0f}, 4.0f, true}),
                         [](const auto& info) { return std::string(info.param.name); });

class GltfRender : public GlTest {};

// --- Textures ---------------------------------------------------------------

// A quad facing +Z, 2 m square about the origin, glTF UVs: (0, 0) at its top-left corner.
int addQuad(GltfBuilder& b, const std::vector<float>& colors = {}) {
    const std::vector<float> positions = {-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0};
    const std::vector<float> uvs = {0, 0, 1, 0, 1, 1, 0, 1};
    const std::vector<std::uint16_t> indices = {0, 2, 1, 0, 3, 2};
    json attributes = {{"POSITION", b.addPositions(positions)}, {"TEXCOORD_0", b.addAccessor(uvs, "VEC2", kGlFloat)}};
    if (!colors.empty()) attributes["COLOR_0"] = b.addAccessor(colors, "VEC4", kGlFloat);
    const int mesh = b.addMesh(attributes, b.addAccessor(indices, "SCALAR", kGlUnsignedShort));
    b.json["meshes"][std::size_t(mesh)]["primitives"][0]["material"] = 0;
    return mesh;
}

// The camera square on to the quad, which fills the middle of the frame.
Scene quadScene() {
    Scene scene = emptyScene();
    scene.camera = {{0, 0, 3}, {0, 0, 0}, 60};
    scene.mirrors[0].center = {0, -50, 0};
    return scene;
}

// 2x2 texels, read nearest: top-left red, top-right green, bottom-left
// blue, bottom-right sRGB mid-grey; by row, then column.
constexpr glm::ivec3 kQuadrants[2][2] = {{{255, 0, 0}, {0, 255, 0}}, {{0, 0, 255}, {128, 128, 128}}};

// The quadrant image as texture 0, sampled nearest.
void addQuadrantTexture(GltfBuilder& b) {
    Image16 image;
    image.width = image.height = 2;
    image.channels = 3;
    for (const auto& row : kQuadrants)
        for (const glm::ivec3& t : row)
            for (int k = 0; k < 3; ++k) image.pixels.push_back(std::uint16_t(t[k] * 257));
    b.json["images"] = {{{"bufferView", b.addView(encodePng(image, 8))}, {"mimeType", "image/png"}}};
    b.json["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9728}}}; // NEAREST
    b.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
}

// Points on the quad near each corner, by row and column as kQuadrants.
constexpr glm::vec3 kQuadCorners[2][2] = {{{-0.7f, 0.7f, 0}, {0.7f, 0.7f, 0}}, {{-0.7f, -0.7f, 0}, {0.7f, -0.7f, 0}}};

// The texel of kQuadrants each corner of the quad should show, by row and column.
void expectCorners(const Scene& scene, const RgbImage& frame, const glm::ivec2 (&texel)[2][2]) {
    for (int row = 0; row < 2; ++row)
        for (int col = 0; col < 2; ++col) {
            const glm::ivec2 at = projectToPixel(scene, kQuadCorners[row][col], {frame.width, frame.height});
            const glm::ivec2 t = texel[row][col];
            EXPECT_EQ(glm::ivec3(frame.at(at.x, at.y)), kQuadrants[t.x][t.y]) << "row " << row << ", column " << col;
        }
}

TEST_F(GltfRender, TextureQuadrantsAreInTheirCornersAndSrgbGreyIsExact) {
    GltfBuilder b;
    useUnlit(b);
    addQuadrantTexture(b);
    b.json["materials"] = {unlitMaterial(glm::vec3(1.0f))};
    b.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    b.addRootNode({{"mesh", addQuad(b)}});
    const Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    const glm::ivec2 same[2][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}};
    expectCorners(scene, renderFrame(scene, FrameRequest{{320, 180}}), same);
}

// A quarter turn and an offset of one in v (the extension's own example,
// at full scale): uv' = (v, 1 - u), the image turned a quarter clockwise on
// the quad, so that its top-left red shows at the quad's top-right.
TEST_F(GltfRender, TextureRotationTurnsTheImageClockwise) {
    GltfBuilder b;
    b.json["extensionsUsed"] = {"KHR_materials_unlit", "KHR_texture_transform"};
    addQuadrantTexture(b);
    b.json["materials"] = {unlitMaterial(glm::vec3(1.0f))};
    b.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {
        {"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.0, 1.0}}, {"rotation", 1.5707963}}}}}};
    b.addRootNode({{"mesh", addQuad(b)}});
    const Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    const glm::ivec2 turned[2][2] = {{{1, 0}, {0, 0}}, {{1, 1}, {0, 1}}};
    expectCorners(scene, renderFrame(scene, FrameRequest{{160, 90}}), turned);
}

// A floor 12 m square in cells x cells quads, its UVs running 0..6 over it,
// with a 64-texel checker of 8-texel squares, mipmapped and repeating.
std::shared_ptr<const GltfAsset> checkerFloor(int cells) {
    GltfBuilder b;
    useUnlit(b);
    std::vector<float> positions, uvs;
    std::vector<std::uint16_t> indices;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float u = float(i) / float(cells), v = float(j) / float(cells);
            positions.insert(positions.end(), {12.0f * u - 6.0f, 0.0f, 12.0f * v - 6.0f});
            uvs.insert(uvs.end(), {6.0f * u, 6.0f * v});
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const auto at = [&](int di, int dj) { return std::uint16_t((j + dj) * (cells + 1) + i + di); };
            // Counter-clockwise seen from above.
            indices.insert(indices.end(), {at(0, 0), at(0, 1), at(1, 1), at(0, 0), at(1, 1), at(1, 0)});
        }
    json attributes = {{"POSITION", b.addPositions(positions)}, {"TEXCOORD_0", b.addAccessor(uvs, "VEC2", kGlFloat)}};
    const int mesh = b.addMesh(attributes, b.addAccessor(indices, "SCALAR", kGlUnsignedShort));
    b.json["meshes"][std::size_t(mesh)]["primitives"][0]["material"] = 0;
    Image16 image;
    image.width = image.height = 64;
    image.channels = 3;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int k = 0; k < 3; ++k) image.pixels.push_back((x / 8 + y / 8) % 2 ? 0xffff : 0x2020);
    b.json["images"] = {{{"bufferView", b.addView(encodePng(image, 8))}, {"mimeType", "image/png"}}};
    b.json["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}}}; // LINEAR, LINEAR_MIPMAP_LINEAR
    b.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
    b.json["materials"] = {unlitMaterial(glm::vec3(1.0f))};
    b.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    b.addRootNode({{"mesh", mesh}});
    return decoded(b);
}

// The mip level comes from the texture coordinates' screen derivatives,
// which a branch makes undefined where a pixel quad straddles a triangle's
// edge: the two-triangle floor then showed a line of the checker's average
// grey along its diagonal, seen from low down. Cut into 8 x 8 cells, the
// same floor has its edges elsewhere; the two agree but for interpolation
// rounding, a code or two, at a handful of pixels.
TEST_F(GltfRender, TextureMipLevelsShowNoTriangleEdges) {
    Scene scene = emptyScene();
    scene.camera = {{0.5f, 1.2f, 6.5f}, {0.0f, 0.0f, 0.0f}, 60};
    scene.mirrors[0].center = {0, -50, 0};
    const FrameRequest request{{320, 180}};
    const RgbImage two = renderFrame(withModel(scene, checkerFloor(1), modelObject(0)), request);
    const RgbImage many = renderFrame(withModel(scene, checkerFloor(8), modelObject(0)), request);
    int far = 0;
    for (int y = 0; y < two.height; ++y)
        for (int x = 0; x < two.width; ++x)
            far += glm::any(
                glm::greaterThan(glm::abs(glm::ivec3(two.at(x, y)) - glm::ivec3(many.at(x, y))), glm::ivec3(24)));
    EXPECT_LE(far, 8) << "pixels that differ by more than 24 between the floor as 2 and as 128 triangles";
}

// --- Winding ------------------------------------------------------------------

// Seen from +Z, the front of a cube is its +Z face. Inside out, the front
// faces are culled and the far face's inside shows instead.
TEST_F(GltfRender, NegativeScaleNodeIsNotInsideOut) {
    for (const glm::vec3 scale : {glm::vec3(1), glm::vec3(-1, 1, 1), glm::vec3(1, -1, -1)}) {
        GltfBuilder b;
        useUnlit(b);
        b.json["materials"] = {unlitMaterial(glm::vec3(1.0f))};
        b.addRootNode({{"mesh", addCube(b, true)}, {"scale", {scale.x, scale.y, scale.z}}});
        const Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
        const FrameRequest request{{160, 90}};
        const RgbImage frame = renderFrame(scene, request);
        // The face the scale turns to +Z: a negative z scale brings the -Z face's colour there.
        const glm::vec3 front = scale.z > 0 ? kFaces[4].color : kFaces[5].color;
        const glm::ivec2 at = projectToPixel(scene, {0, 0, 0.5f}, request.size);
        EXPECT_EQ(glm::ivec3(frame.at(at.x, at.y)), glm::ivec3(front * 255.0f))
            << "scale " << scale.x << " " << scale.y << " " << scale.z;
    }
}

// --- Alpha --------------------------------------------------------------------

// Alpha runs from 0 at the quad's left edge to 1 at its right (COLOR_0):
// MASK keeps exactly the part at or above the cutoff.
TEST_F(GltfRender, MaskCutsAtTheCutoff) {
    const float cutoff = 0.35f;
    GltfBuilder b;
    useUnlit(b);
    b.json["materials"] = {unlitMaterial(glm::vec3(0.0f, 0.0f, 1.0f))};
    b.json["materials"][0]["alphaMode"] = "MASK";
    b.json["materials"][0]["alphaCutoff"] = cutoff;
    b.addRootNode({{"mesh", addQuad(b, {1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0})}});
    const Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    const FrameRequest request{{320, 180}};
    const RgbImage frame = renderFrame(scene, request);
    // The sky's grey within a step of 8-bit rounding (it goes through the sRGB curve and back).
    const glm::ivec3 sky(128), quad(0, 0, 255);
    // A twentieth of the quad either side of the cut: several pixels at this size.
    for (const float alpha : {cutoff - 0.05f, cutoff + 0.05f}) {
        const glm::ivec2 at = projectToPixel(scene, {2.0f * alpha - 1.0f, 0, 0}, request.size);
        const glm::ivec3 got(frame.at(at.x, at.y)), want = alpha < cutoff ? sky : quad;
        EXPECT_TRUE(glm::all(glm::lessThanEqual(glm::abs(got - want), glm::ivec3(1))))
            << "alpha " << alpha << ": got " << got.r << " " << got.g << " " << got.b;
    }
}

// --- Lighting ---------------------------------------------------------------

// A roof of two slopes facing the light differently; no normals in the
// file, so the loader gives each triangle its own. The same roof with those
// face normals written out must shade the same, and the two slopes apart.
TEST_F(GltfRender, PrimitiveWithoutNormalsIsLitFaceByFace) {
    // Two triangles: the left slope (normal towards -x, +y) and the right (+x, +y).
    const std::vector<float> positions = {-1, -0.5f, 0.5f, 0, 0.5f,  0.5f, 0, 0.5f, -0.5f,
                                          0,  0.5f,  0.5f, 1, -0.5f, 0.5f, 0, 0.5f, -0.5f};
    const glm::vec3 left = glm::normalize(glm::vec3(-1, 1, 0)), right = glm::normalize(glm::vec3(1, 1, 0));
    const std::vector<float> normals = {left.x,  left.y,  left.z,  left.x,  left.y,  left.z,
                                        left.x,  left.y,  left.z,  right.x, right.y, right.z,
                                        right.x, right.y, right.z, right.x, right.y, right.z};
    Scene scene = emptyScene();
    scene.camera = {{0, 3, 2.5f}, {0, 0, 0}, 60};
    scene.mirrors[0].center = {0, -50, 0};
    scene.lights = {Light{LightType::Directional, {-1.0f, -0.4f, -0.3f}}};
    const FrameRequest request{{320, 180}};
    std::vector<RgbImage> frames;
    for (const bool withNormals : {false, true}) {
        GltfBuilder b;
        b.json["materials"] = {{{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}}};
        json attributes = {{"POSITION", b.addPositions(positions)}};
        if (withNormals) attributes["NORMAL"] = b.addAccessor(normals, "VEC3", kGlFloat);
        const int mesh = b.addMesh(attributes);
        b.json["meshes"][std::size_t(mesh)]["primitives"][0]["material"] = 0;
        b.addRootNode({{"mesh", mesh}});
        frames.push_back(renderFrame(withModel(scene, decoded(b), modelObject(0)), request));
    }
    EXPECT_EQ(differingPixels(frames[0], frames[1]), 0);
    // The triangles' centroids.
    const glm::ivec2 l = projectToPixel(scene, {-1.0f / 3, 1.0f / 6, 1.0f / 6}, request.size);
    const glm::ivec2 r = projectToPixel(scene, {1.0f / 3, 1.0f / 6, 1.0f / 6}, request.size);
    // The light comes from +x: the right slope faces it, the left turns away.
    EXPECT_GT(int(frames[0].at(r.x, r.y).g), int(frames[0].at(l.x, l.y).g) + 20);
}

// --- Draw calls ---------------------------------------------------------------

// However many nodes share the cube, it is one draw (and their triangles all count).
TEST_F(GltfRender, NodesSharingAMeshAreOneDraw) {
    std::vector<int> drawCalls;
    for (const int nodes : {1, 40}) {
        GltfBuilder b;
        useUnlit(b);
        b.json["materials"] = {unlitMaterial(glm::vec3(0.2f, 0.6f, 0.2f))};
        const int mesh = addCube(b, false);
        for (int i = 0; i < nodes; ++i)
            b.addRootNode({{"mesh", mesh},
                           {"translation", {float(i % 8) - 3.5f, float(i / 8) * 0.6f, 0}},
                           {"scale", {0.3, 0.3, 0.3}}});
        Scene scene = emptyScene();
        scene.camera = {{0, 1.5f, 9}, {0, 1.2f, 0}, 60};
        scene.mirrors[0].center = {0, -50, 0};
        scene = withModel(scene, decoded(b), modelObject(0));
        render::Renderer renderer({64}, flatNormalMap(64, 32));
        FrameRequest request{{160, 90}};
        request.drawBall = false;
        renderFrame(renderer, scene, request);
        drawCalls.push_back(renderer.lastStats().drawCalls);
        EXPECT_EQ(renderer.lastStats().triangles, 12LL * nodes) << nodes << " nodes";
    }
    EXPECT_EQ(drawCalls[0], drawCalls[1]);
}

// --- The capture --------------------------------------------------------------

// An orbiting glTF cube beside a still one: each frame captures only some
// texels, and still shows what a fresh capture of everything shows.
TEST_F(GltfRender, OrbitingModelRecapturesOnlyWhatItCovered) {
    GltfBuilder b;
    b.json["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.8, 0.3, 0.1, 1.0}}, {"metallicFactor", 0.2}, {"roughnessFactor", 0.5}}}}};
    b.addRootNode({{"mesh", addCube(b, true)}, {"scale", {0.5, 0.5, 0.5}}});
    Scene scene = stillDemoScene();
    scene.models.push_back({"cube.glb", decoded(b)});
    Object still = modelObject(0), orbiting = modelObject(0);
    still.center = {-2.0f, 0.5f, -1.0f};
    orbiting.center = {2.0f, 1.0f, 0.0f};
    orbiting.orbit = Orbit{{0, 1, 0}, {0, 1, 0}, 4.0f};
    scene.objects.push_back(still);
    scene.objects.push_back(orbiting);
    constexpr int kCube = 128;
    render::Renderer tracking({kCube}, flatNormalMap(64, 32));
    FrameRequest request{{160, 90}};
    request.cubeSize = kCube;
    for (int frame = 0; frame <= 4; ++frame) {
        request.timeS = frame * 0.25;
        const RgbImage incremental = renderFrame(tracking, scene, request);
        if (frame > 0) {
            EXPECT_GT(tracking.lastStats().captureTexels, 0) << "the orbit went unseen, frame " << frame;
            EXPECT_LT(tracking.lastStats().captureTexels, 6LL * kCube * kCube) << "frame " << frame;
        }
        render::Renderer fresh({kCube}, flatNormalMap(64, 32));
        EXPECT_EQ(differingBytes(incremental, renderFrame(fresh, scene, request)), 0u) << "frame " << frame;
    }
}

// --- Shading ------------------------------------------------------------------

// Square on to the light and the camera (n = l = v = h), the BRDF of
// Appendix B reduces to numbers: Fresnel is F0, and at roughness 1 GGX's D
// is 1/pi and the height-correlated visibility 1/4.
// Times pi (the scene's light units), a dielectric (F0 0.04) gives
// 0.96 diffuse + 0.04/4 specular = 0.97 of the light; a metal gives its
// base colour / 4. Ambient adds its share of the diffuse colour.
struct ShadingCase {
    const char* name;
    glm::vec3 baseColor; // linear
    float metallic;
    glm::vec3 expectedLinear; // per unit of light, before ambient
    float ambientShare;       // of the base colour that ambient lights
};

class GltfShading : public GlTest, public ::testing::WithParamInterface<ShadingCase> {};

TEST_P(GltfShading, SquareOnRoughSurfaceShowsTheBrdfsValue) {
    const ShadingCase& c = GetParam();
    GltfBuilder b;
    b.json["materials"] = {{{"pbrMetallicRoughness",
                             {{"baseColorFactor", {c.baseColor.r, c.baseColor.g, c.baseColor.b, 1.0}},
                              {"metallicFactor", c.metallic},
                              {"roughnessFactor", 1.0}}}}};
    b.addRootNode({{"mesh", addQuad(b)}});
    Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    const float light = 0.6f;
    scene.ambient = 0.2f;
    scene.lights = {Light{LightType::Directional, {0, 0, -1}, glm::vec3(1.0f), light}};
    const FrameRequest request{{160, 90}};
    const RgbImage frame = renderFrame(scene, request);
    const glm::vec3 expected =
        linearToSrgb(c.expectedLinear * light + scene.ambient * c.ambientShare * c.baseColor) * 255.0f;
    const glm::ivec2 at = projectToPixel(scene, {0, 0, 0}, request.size);
    const glm::ivec3 got(frame.at(at.x, at.y));
    // One step of 8-bit rounding.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 1.0f) << "channel " << k;
}

INSTANTIATE_TEST_SUITE_P(
    Materials, GltfShading,
    ::testing::Values(ShadingCase{"white_dielectric", glm::vec3(1.0f), 0.0f, glm::vec3(0.97f), 1.0f},
                      ShadingCase{"orange_dielectric",
                                  {0.9f, 0.4f, 0.1f},
                                  0.0f,
                                  glm::vec3(0.96f) * glm::vec3(0.9f, 0.4f, 0.1f) + 0.01f,
                                  1.0f},
                      ShadingCase{
                          "copper_metal", {0.95f, 0.64f, 0.54f}, 1.0f, glm::vec3(0.95f, 0.64f, 0.54f) * 0.25f, 0.0f}),
    [](const auto& info) { return std::string(info.param.name); });

// --- Blending -----------------------------------------------------------------

// Two half-transparent quads before an opaque one: each blends over what is
// behind it, the farther first, whatever order the file lists them in.
TEST_F(GltfRender, BlendDrawsBackToFrontOverTheOpaque) {
    GltfBuilder b;
    useUnlit(b);
    const auto blended = [](glm::vec3 c) {
        json m = unlitMaterial(c);
        m["pbrMetallicRoughness"]["baseColorFactor"][3] = 0.5;
        m["alphaMode"] = "BLEND";
        return m;
    };
    b.json["materials"] = {blended({1, 0, 0}), blended({0, 0, 1}), unlitMaterial({0, 1, 0})};
    for (int m = 0; m < 3; ++m) {
        const int mesh = addQuad(b);
        b.json["meshes"][std::size_t(mesh)]["primitives"][0]["material"] = m;
        // Red nearest, listed first; blue between; the opaque green at the back.
        b.addRootNode({{"mesh", mesh}, {"translation", {0, 0, -0.5 * m}}});
    }
    const Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    const FrameRequest request{{160, 90}};
    const RgbImage frame = renderFrame(scene, request);
    // Linear light: blue over green, then red over that.
    const glm::vec3 linear = 0.5f * glm::vec3(1, 0, 0) + 0.5f * (0.5f * glm::vec3(0, 0, 1) + 0.5f * glm::vec3(0, 1, 0));
    const glm::vec3 expected = linearToSrgb(linear) * 255.0f;
    const glm::ivec2 at = projectToPixel(scene, {0, 0, 0}, request.size);
    const glm::ivec3 got(frame.at(at.x, at.y));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 1.0f) << "channel " << k;
}

// With nothing opaque behind it, a half-transparent quad blends over the
// sky, which must not be drawn over it afterwards.
TEST_F(GltfRender, BlendShowsTheSkyThrough) {
    GltfBuilder b;
    useUnlit(b);
    json material = unlitMaterial({1, 0, 0});
    material["pbrMetallicRoughness"]["baseColorFactor"][3] = 0.5;
    material["alphaMode"] = "BLEND";
    b.json["materials"] = {material};
    b.addRootNode({{"mesh", addQuad(b)}});
    const Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    const FrameRequest request{{160, 90}};
    const RgbImage frame = renderFrame(scene, request);
    const glm::vec3 linear = 0.5f * glm::vec3(1, 0, 0) + 0.5f * srgbToLinear(scene.sky.top);
    const glm::vec3 expected = linearToSrgb(linear) * 255.0f;
    const glm::ivec2 at = projectToPixel(scene, {0, 0, 0}, request.size);
    const glm::ivec3 got(frame.at(at.x, at.y));
    // The sky is stored as a code before the quad blends over it, and
    // llvmpipe's encode under blending rounds to within a code, not always
    // to the nearest: a code and a half. The sky drawn over the quad would
    // show grey, 95 codes off in red.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 1.5f) << "channel " << k;
}

// --- Texture sets, transforms, emission, normal maps --------------------------

std::vector<std::uint8_t> solidPng(glm::ivec3 texel) {
    Image16 image;
    image.width = image.height = 1;
    image.channels = 3;
    for (int k = 0; k < 3; ++k) image.pixels.push_back(std::uint16_t(texel[k] * 257));
    return encodePng(image, 8);
}

// The quadrant texture read through TEXCOORD_1 and a KHR_texture_transform
// that keeps the top-right quarter: every corner shows green. Read through
// TEXCOORD_0 (a constant far from it) it would be red, and without the
// transform each corner its own colour.
TEST_F(GltfRender, TextureTransformAndSecondUvSetPickTheTexels) {
    GltfBuilder b;
    b.json["extensionsUsed"] = {"KHR_materials_unlit", "KHR_texture_transform"};
    addQuadrantTexture(b);
    b.json["materials"] = {unlitMaterial(glm::vec3(1.0f))};
    b.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {
        {"index", 0},
        {"texCoord", 1},
        {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.0}}, {"scale", {0.5, 0.5}}}}}}};
    const int mesh = addQuad(b);
    // The quad's own UVs become set 1; set 0 is a constant that lands on red.
    json& attributes = b.json["meshes"][std::size_t(mesh)]["primitives"][0]["attributes"];
    attributes["TEXCOORD_1"] = attributes["TEXCOORD_0"];
    attributes["TEXCOORD_0"] =
        b.addAccessor(std::vector<float>{-0.8f, 0.9f, -0.8f, 0.9f, -0.8f, 0.9f, -0.8f, 0.9f}, "VEC2", kGlFloat);
    b.addRootNode({{"mesh", mesh}});
    const Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    const glm::ivec2 green[2][2] = {{{0, 1}, {0, 1}}, {{0, 1}, {0, 1}}};
    expectCorners(scene, renderFrame(scene, FrameRequest{{160, 90}}), green);
}

// With no light at all, a black surface shows its emission alone: the factor
// times an sRGB emissive texture.
TEST_F(GltfRender, EmissionIsFactorTimesTexture) {
    GltfBuilder b;
    b.json["images"] = {{{"bufferView", b.addView(solidPng({200, 100, 50}))}, {"mimeType", "image/png"}}};
    b.json["textures"] = {{{"source", 0}}};
    b.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0.0}}},
                            {"emissiveFactor", {0.5, 1.0, 1.0}},
                            {"emissiveTexture", {{"index", 0}}}}};
    b.addRootNode({{"mesh", addQuad(b)}});
    Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    scene.lights.clear();
    scene.ambient = 0.0f;
    const FrameRequest request{{160, 90}};
    const RgbImage frame = renderFrame(scene, request);
    const glm::vec3 expected =
        linearToSrgb(glm::vec3(0.5f, 1.0f, 1.0f) * srgbToLinear(glm::vec3(200, 100, 50) / 255.0f));
    const glm::ivec2 at = projectToPixel(scene, {0, 0, 0}, request.size);
    const glm::ivec3 got(frame.at(at.x, at.y));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k] * 255.0f, 1.0f) << "channel " << k;
}

// A quad's pixel at its centre under the given material, alone in the
// scene with `ambient` and either the scene's default light or none.
glm::ivec3 quadCentre(const json& material, std::vector<std::vector<std::uint8_t>> images, float ambient, bool lit) {
    GltfBuilder b;
    for (std::size_t i = 0; i < images.size(); ++i) {
        b.json["images"].push_back({{"bufferView", b.addView(images[i])}, {"mimeType", "image/png"}});
        b.json["textures"].push_back({{"source", i}});
    }
    b.json["materials"] = {material};
    b.addRootNode({{"mesh", addQuad(b)}});
    Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
    if (!lit) scene.lights.clear();
    scene.ambient = ambient;
    const FrameRequest request{{160, 90}};
    const RgbImage frame = renderFrame(scene, request);
    const glm::ivec2 at = projectToPixel(scene, {0, 0, 0}, request.size);
    return glm::ivec3(frame.at(at.x, at.y));
}

// The texture's B (metalness) and G (roughness) multiply the factors: a
// texel of metal 0 and roughness 128/255 under factors of 1 shades as
// factors of 0 and 128/255 with no texture, to rounding. Metal at factor 1
// with no texture is far darker here (a metal has no diffuse), so the
// texture is seen to act.
TEST_F(GltfRender, MetallicRoughnessTextureScalesTheFactors) {
    const json textured = {
        {"pbrMetallicRoughness",
         {{"metallicFactor", 1.0}, {"roughnessFactor", 1.0}, {"metallicRoughnessTexture", {{"index", 0}}}}}};
    const json factors = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 128.0 / 255.0}}}};
    const json metal = {{"pbrMetallicRoughness", {{"metallicFactor", 1.0}, {"roughnessFactor", 1.0}}}};
    const glm::ivec3 a = quadCentre(textured, {solidPng({0, 128, 0})}, 0.25f, true);
    const glm::ivec3 b = quadCentre(factors, {}, 0.25f, true);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1) << "channel " << k;
    EXPECT_LT(quadCentre(metal, {}, 0.25f, true).r + 40, a.r);
}

// Occlusion darkens the light from all around, ambient here, by
// 1 + strength * (texel - 1), and not the direct light: glTF's occlusion is
// of indirect light. Expected levels come from the unoccluded pixel's byte,
// so one code of its rounding and one of the result's are allowed.
TEST_F(GltfRender, OcclusionTextureDarkensOnlyTheAmbientTerm) {
    const auto material = [](double strength) {
        json m = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}};
        if (strength > 0.0) m["occlusionTexture"] = {{"index", 0}, {"strength", strength}};
        return m;
    };
    const std::vector<std::vector<std::uint8_t>> grey = {solidPng({128, 128, 128})};
    const int open = quadCentre(material(0.0), {}, 0.5f, false).r;
    for (const double strength : {1.0, 0.5}) {
        const double occlusion = 1.0 + strength * (128.0 / 255.0 - 1.0);
        const float expected =
            linearToSrgb(glm::vec3(srgbToLinear(glm::vec3(float(open) / 255.0f)).x * float(occlusion))).x;
        EXPECT_NEAR(quadCentre(material(strength), grey, 0.5f, false).r, expected * 255.0f, 2.0f)
            << "strength " << strength;
    }
    const glm::ivec3 direct = quadCentre(material(1.0), grey, 0.0f, true),
                     bare = quadCentre(material(0.0), {}, 0.0f, true);
    EXPECT_GT(bare.r, 40) << "the direct light reaches the quad";
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(direct[k], bare[k], 1) << "channel " << k;
}

// A normal texture whose one texel leans towards +u (the quad's +x), lit
// from +x at a grazing angle: brighter than the flat quad, and darker when
// the light comes from -x. Read in the file's tangents or, without them, in
// the frame from screen-space derivatives: the same light within a few codes.
TEST_F(GltfRender, NormalTextureLeansTheSurfaceTowardsPlusU) {
    const auto brightness = [](bool normalMap, bool tangents, float lightX) {
        GltfBuilder b;
        // (0.6, 0, 0.8) in tangent space, encoded n * 0.5 + 0.5.
        b.json["images"] = {{{"bufferView", b.addView(solidPng({204, 128, 230}))}, {"mimeType", "image/png"}}};
        b.json["textures"] = {{{"source", 0}}};
        b.json["materials"] = {{{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}}};
        if (normalMap) b.json["materials"][0]["normalTexture"] = {{"index", 0}};
        const int mesh = addQuad(b);
        json& attributes = b.json["meshes"][std::size_t(mesh)]["primitives"][0]["attributes"];
        attributes["NORMAL"] = b.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", kGlFloat);
        if (tangents)
            attributes["TANGENT"] =
                b.addAccessor(std::vector<float>{1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4", kGlFloat);
        b.addRootNode({{"mesh", mesh}});
        Scene scene = withModel(quadScene(), decoded(b), modelObject(0));
        scene.ambient = 0.0f;
        scene.lights = {Light{LightType::Directional, {-lightX, 0, -0.3f}}};
        const FrameRequest request{{160, 90}};
        const RgbImage frame = renderFrame(scene, request);
        const glm::ivec2 at = projectToPixel(scene, {0.2f, 0.2f, 0}, request.size);
        return int(frame.at(at.x, at.y).g);
    };
    const int flat = brightness(false, false, 1.0f);
    for (const bool tangents : {true, false}) {
        EXPECT_GT(brightness(true, tangents, 1.0f), flat + 20) << "tangents " << tangents;
        EXPECT_LT(brightness(true, tangents, -1.0f), flat - 20) << "tangents " << tangents;
    }
    EXPECT_NEAR(brightness(true, true, 1.0f), brightness(true, false, 1.0f), 3);
}

// The models are uploaded when the scene's list names other assets, not
// every frame: the upload time, a running total, stands still between.
TEST_F(GltfRender, ModelsUploadOnlyWhenTheListChanges) {
    const auto cubeAsset = [] {
        GltfBuilder b;
        b.json["materials"] = {{{"pbrMetallicRoughness", json::object()}}};
        b.addRootNode({{"mesh", addCube(b, false)}});
        return decoded(b);
    };
    Scene scene = withModel(quadScene(), cubeAsset(), modelObject(0));
    render::Renderer renderer({64}, flatNormalMap(64, 32));
    const FrameRequest request{{64, 36}};
    renderFrame(renderer, scene, request);
    const double first = renderer.modelUploadMs();
    EXPECT_GT(first, 0.0);
    scene.objects[0].center.x = 0.5f; // a model that moves is not uploaded again
    renderFrame(renderer, scene, request);
    EXPECT_EQ(renderer.modelUploadMs(), first);
    scene.models[0].asset = cubeAsset(); // the same file's content, but another asset
    renderFrame(renderer, scene, request);
    EXPECT_GT(renderer.modelUploadMs(), first);
}

} // namespace
} // namespace dimple::test
