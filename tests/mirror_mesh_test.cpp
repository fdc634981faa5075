// A glTF mesh as the mirror, as the scene file and --mirror-mesh name it:
// which node, where it is placed, the keys a sphere has instead, and every
// file that cannot be a mirror, each one line naming the file and why. The
// files are made here (support/mirror_shapes.h).

#include "app/session.h"
#include "scene/mirror_mesh.h"
#include "scene/png_image.h"
#include "scene/scene_json.h"
#include "support/mirror_shapes.h"
#include "support/temp_dir.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace dimple {
namespace {

using test::GltfBuilder;

class MirrorMeshScene : public testing::Test {
protected:
    void SetUp() override {
        GltfBuilder one;
        one.addRootNode({{"name", "Ball"}, {"mesh", test::addMirrorMesh(one, test::uvSphere(0.5f, 24, 12))}});
        one.write(dir.file("sphere.glb"), true);
        // Two meshes, one of them moved and scaled by its node, and a node with none.
        GltfBuilder two;
        const int sphere = test::addMirrorMesh(two, test::uvSphere(1.0f, 24, 12));
        two.addRootNode({{"name", "Left"}, {"mesh", sphere}});
        two.addRootNode({{"name", "Right"}, {"mesh", sphere}, {"translation", {3, 0, 0}}, {"scale", {2, 2, 2}}});
        two.addRootNode({{"name", "Empty"}});
        two.write(dir.file("two.glb"), true);
    }

    Result<Scene> parse(const std::string& ball) {
        return parseScene(R"({"ball": )" + ball + "}", dir.file("scene.json"));
    }
    MirrorDesc parseOk(const std::string& ball) {
        Result<Scene> scene = parse(ball);
        EXPECT_TRUE(scene.ok()) << scene.error().message;
        return scene ? scene->mirrors.at(0) : MirrorDesc{};
    }
    std::string error(const std::string& ball) {
        Result<Scene> scene = parse(ball);
        EXPECT_FALSE(scene.ok());
        return scene ? "" : scene.error().message;
    }
    void writeMesh(const std::string& name, const Mesh& mesh, test::MeshAttributes attributes = {}) {
        GltfBuilder b;
        b.addRootNode({{"name", "Only"}, {"mesh", test::addMirrorMesh(b, mesh, attributes)}});
        b.write(dir.file(name), true);
    }

    test::TempDir dir;
};

TEST_F(MirrorMeshScene, TheFilesOnlyMeshIsTheMirrorCapturedFromItsBoundsCentre) {
    const MirrorDesc ball = parseOk(R"({"mesh": {"path": "sphere.glb"}, "position": [1, 2, 3]})");
    ASSERT_TRUE(ball.mesh);
    // Each pole ring has one triangle of no area per quad: dropped.
    EXPECT_EQ(triangleCount(ball.mesh->mesh), 24u * 12u * 2u - 2u * 24u);
    // The sphere's poles and seam put its box exactly at +-0.5: the centre is the position.
    EXPECT_NEAR(glm::distance(ball.center, glm::vec3(1, 2, 3)), 0.0f, 1e-5f);
    EXPECT_NEAR(ball.radius, 0.5f, 1e-5f);
    EXPECT_EQ(mirrorMetresPerUnit(ball), 1.0f) << "craters are in metres on a mesh";
    EXPECT_FALSE(ball.mesh->tangentsGenerated) << "the file gave TANGENT";
}

TEST_F(MirrorMeshScene, TheNodesWorldTransformThenTheBallsPlacementPlaceIt) {
    const MirrorDesc ball =
        parseOk(R"({"mesh": {"path": "two.glb", "node": "Right"}, "position": [0, 1, 0], "scale": 0.5,
                    "rotation_deg": [0, 90, 0]})");
    ASSERT_TRUE(ball.mesh);
    // Radius 1 scaled by 2 in the file, then by 0.5: 1 m. The file's move of
    // 3 along X is scaled to 1.5, then turned 90 degrees about Y to -Z.
    EXPECT_NEAR(ball.radius, 1.0f, 1e-4f);
    EXPECT_NEAR(glm::distance(ball.center, glm::vec3(0.0f, 1.0f, -1.5f)), 0.0f, 1e-4f);
    const glm::mat4 model = mirrorModel(ball);
    EXPECT_NEAR(glm::length(glm::vec3(model[0])), 1.0f, 1e-6f) << "the model matrix is rigid; the scale is in the mesh";
}

TEST_F(MirrorMeshScene, CaptureCenterAndNormalMapSizeAreTaken) {
    const MirrorDesc ball =
        parseOk(R"({"mesh": {"path": "sphere.glb"}, "capture_center": [0, 0.1, 0], "normal_map_size": [256, 128]})");
    EXPECT_EQ(ball.center, glm::vec3(0.0f, 0.1f, 0.0f));
    EXPECT_NEAR(ball.radius, 0.6f, 1e-3f) << "from the capture centre, the far pole is 0.6 away";
    EXPECT_EQ(ball.normalMapSize, glm::ivec2(256, 128));
}

TEST_F(MirrorMeshScene, ChoosingAmongMeshesNeedsANodeAndTheErrorNamesThem) {
    const std::string e = error(R"({"mesh": {"path": "two.glb"}})");
    EXPECT_NE(e.find("ball.mesh"), std::string::npos) << e;
    EXPECT_NE(e.find(R"("Left", "Right")"), std::string::npos) << e;
    EXPECT_EQ(e.find("Empty"), std::string::npos) << "only the nodes with a mesh are offered: " << e;
    EXPECT_NE(error(R"({"mesh": {"path": "two.glb", "node": "Middle"}})").find(R"(node "Middle" does not exist)"),
              std::string::npos);
    EXPECT_NE(error(R"({"mesh": {"path": "two.glb", "node": "Empty"}})").find(R"(node "Empty" has no mesh)"),
              std::string::npos);
}

TEST_F(MirrorMeshScene, SphereKeysBesideAMeshAndMeshKeysWithoutOneAreErrors) {
    EXPECT_NE(error(R"({"mesh": {"path": "sphere.glb"}, "radius": 2})").find("ball.radius: not for a mesh mirror"),
              std::string::npos);
    EXPECT_NE(error(R"({"mesh": {"path": "sphere.glb"}, "center": [0, 1, 0]})").find("ball.center: not for a mesh"),
              std::string::npos);
    EXPECT_NE(error(R"({"position": [0, 1, 0]})").find("ball.position: only for a mesh mirror"), std::string::npos);
    EXPECT_NE(error(R"({"mesh": {"path": "sphere.glb", "nod": "Ball"}})").find("ball.mesh: unknown key \"nod\""),
              std::string::npos);
    EXPECT_NE(error(R"({"mesh": {}})").find(R"(ball.mesh: missing "path")"), std::string::npos);
    EXPECT_NE(error(R"({"normal_map_size": [100.5, 50]})").find("ball.normal_map_size: expected [width, height]"),
              std::string::npos);
}

TEST_F(MirrorMeshScene, AMeshWithoutUvsIsRefused) {
    writeMesh("bare.glb", test::uvSphere(1.0f, 8, 4), {.texcoords = false, .tangents = false});
    EXPECT_NE(error(R"({"mesh": {"path": "bare.glb"}})").find("has no TEXCOORD_0"), std::string::npos);
}

TEST_F(MirrorMeshScene, AMeshOfOnlyZeroAreaTrianglesIsRefused) {
    Mesh flat = test::uvSphere(1.0f, 8, 4);
    for (Vertex& v : flat.vertices) v.position = glm::vec3(v.position.x, 0.0f, 0.0f); // every triangle on a line
    writeMesh("line.glb", flat);
    EXPECT_NE(error(R"({"mesh": {"path": "line.glb"}})").find("every one of its 64 triangles has zero area"),
              std::string::npos);
}

TEST_F(MirrorMeshScene, AMeshOverTheTriangleLimitIsRefusedBeforeItIsBuilt) {
    // 16-bit indices, all naming one vertex: 12 MB for the file, and the
    // limit is checked before any triangle is used.
    GltfBuilder b;
    const int mesh = test::addMirrorMesh(b, test::uvSphere(1.0f, 4, 2));
    const std::vector<std::uint16_t> indices(3 * (kMaxMirrorTriangles + 1), 0);
    b.json["meshes"][mesh]["primitives"][0]["indices"] = b.addAccessor(indices, "SCALAR", test::kGlUnsignedShort);
    b.addRootNode({{"mesh", mesh}});
    b.write(dir.file("huge.glb"), true);
    EXPECT_NE(error(R"({"mesh": {"path": "huge.glb"}})").find("has 2000001 triangles, more than a mirror's 2000000"),
              std::string::npos);
}

TEST_F(MirrorMeshScene, TheCommandLinesMeshReplacesTheBallAndTakesANodeAfterAColon) {
    EXPECT_EQ(app::mirrorMeshArgument("a/b.glb").path, "a/b.glb");
    EXPECT_EQ(app::mirrorMeshArgument("a/b.glb").node, "");
    EXPECT_EQ(app::mirrorMeshArgument("a/b.glb:Right").path, "a/b.glb");
    EXPECT_EQ(app::mirrorMeshArgument("a/b.glb:Right").node, "Right");

    app::SceneOptions options;
    options.mirrorMesh = dir.file("two.glb") + ":Right";
    const auto session = app::loadSession(options, 4096);
    ASSERT_TRUE(session.ok()) << session.error().message;
    const MirrorDesc& ball = session->scene.mirrors.at(0);
    ASSERT_TRUE(ball.mesh);
    EXPECT_NEAR(glm::distance(ball.center, glm::vec3(3, 0, 0)), 0.0f, 1e-4f) << "placed as in its file";
    EXPECT_NEAR(ball.radius, 2.0f, 1e-4f);
    // No map given: a flat, square one of the documented size.
    EXPECT_EQ(session->normalMap.width, app::kDefaultNormalMapWidth);
    EXPECT_EQ(session->normalMap.height, app::kDefaultNormalMapWidth);

    options.mirrorMesh = dir.file("two.glb") + ":Nowhere";
    const auto missing = app::loadSession(options, 4096);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message.rfind("--mirror-mesh: ", 0), 0u) << missing.error().message;
}

TEST_F(MirrorMeshScene, TheMaterialsNormalTextureIsTheMapWithItsScaleApplied) {
    // 2 x 2 texels: the top row leans +x (0.6, 0, 0.8), the bottom row is flat.
    Image16 image{2, 2, 3, {}};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            for (const float n : y == 0 ? std::array{0.6f, 0.0f, 0.8f} : std::array{0.0f, 0.0f, 1.0f})
                image.pixels.push_back(std::uint16_t(std::lround((n * 0.5f + 0.5f) * 255.0f) * 257));
    GltfBuilder b;
    const std::vector<std::uint8_t> png = encodePng(image, 8);
    b.json["images"] = {{{"bufferView", b.addView(png)}, {"mimeType", "image/png"}}};
    b.json["textures"] = {{{"source", 0}}};
    b.json["materials"] = {{{"normalTexture", {{"index", 0}, {"scale", 0.5}}}}};
    const int mesh = test::addMirrorMesh(b, test::uvSphere(1.0f, 8, 4));
    b.json["meshes"][mesh]["primitives"][0]["material"] = 0;
    b.addRootNode({{"mesh", mesh}});
    b.write(dir.file("mapped.glb"), true);

    app::SceneOptions options;
    options.mirrorMesh = dir.file("mapped.glb");
    const auto session = app::loadSession(options, 4096);
    ASSERT_TRUE(session.ok()) << session.error().message;
    const NormalMapImage& map = session->normalMap;
    ASSERT_EQ(map.width, 2);
    ASSERT_EQ(map.height, 2);
    // The map's rows run bottom to top: the image's top row is its last.
    // glTF's scale stretches x and y: (0.3, 0, 0.8), made unit. 8 bits: 1/255.
    const glm::vec3 leaning = glm::vec3(map.texels[2]), flat = glm::vec3(map.texels[0]);
    EXPECT_NEAR(glm::distance(leaning, glm::normalize(glm::vec3(0.3f, 0.0f, 0.8f))), 0.0f, 0.01f);
    EXPECT_NEAR(glm::distance(flat, glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f, 0.01f);
}

} // namespace
} // namespace dimple
