// glTF files as a person names them on the command line: `--scene x.glb`
// renders, benches and opens in the window; a broken file is one line and
// status 2 with nothing written; --camera-index picks the file's camera;
// and a scene file naming a glTF twice warns about it once.

#include "cli/cli_fixture.h"
#include "support/gltf_shapes.h"
#include "support/temp_dir.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace dimple::test {
namespace {

// A 1 m box, and a folder for what the commands write.
class GltfCli : public ::testing::Test {
protected:
    void SetUp() override {
        GltfBuilder b;
        b.addRootNode({{"mesh", addBoxMesh(b, glm::vec3(1.0f))}});
        b.write(in.file("box.glb"), true);
    }

    TempDir in, out;
};

TEST_F(GltfCli, RenderOfAGlbWritesThePicture) {
    // The extension in capitals is still a glTF.
    std::filesystem::copy_file(in.file("box.glb"), in.file("BOX.GLB"));
    for (const char* name : {"box.glb", "BOX.GLB"}) {
        SCOPED_TRACE(name);
        const ProcessResult r =
            runDimple({"render", "--scene", in.file(name), "--out", out.file("box.png"), "--size", "64x36"});
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        const RgbImage picture = readRgbPng(out.file("box.png"));
        EXPECT_EQ(picture.width, 64);
        EXPECT_EQ(picture.height, 36);
    }
}

TEST_F(GltfCli, BenchAndTheHeadlessWindowTakeAGlb) {
    const ProcessResult bench = runDimple({"bench", "--scene", in.file("box.glb"), "--frames", "2", "--size", "64x36"});
    ASSERT_EQ(bench.status, 0) << bench.err;
    const nlohmann::json report = nlohmann::json::parse(bench.out, nullptr, false);
    ASSERT_TRUE(report.is_object()) << bench.out;
    EXPECT_EQ(report["scene"], in.file("box.glb"));
    EXPECT_EQ(report["objects"], 1) << "the model, and none of the demo's";
    // No display: the window renders headless to its screenshot.
    const ProcessResult window =
        runDimple({"--scene", in.file("box.glb"), "--screenshot", out.file("shot.png"), "--size", "64x36"});
    ASSERT_EQ(window.status, 0) << window.err;
    EXPECT_EQ(readRgbPng(out.file("shot.png")).width, 64);
}

// Broken, or needing what dimple cannot read: the loader's one line, for
// every command, and nothing written.
TEST_F(GltfCli, ABadGlbIsOneErrorLineAndStatusTwoWritingNothing) {
    std::ofstream(in.file("broken.glb"), std::ios::binary) << "glTF but not really";
    GltfBuilder draco;
    draco.addRootNode({{"mesh", addBoxMesh(draco, glm::vec3(1.0f))}});
    draco.json["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    draco.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    draco.write(in.file("draco.glb"), true);
    const struct {
        std::string file, where;
    } files[] = {{in.file("broken.glb"), ": GLB: "}, {in.file("draco.glb"), ": extensionsRequired[0]: "}};
    for (const auto& [file, where] : files) {
        const std::vector<std::vector<std::string>> commands = {{"render", "--scene", file, "--out", out.file("x.png")},
                                                                {"bench", "--scene", file, "--frames", "1"},
                                                                {"--scene", file, "--screenshot", out.file("x.png")}};
        for (const std::vector<std::string>& args : commands) {
            SCOPED_TRACE(args[0] + " " + file);
            const ProcessResult r = runDimple(args);
            EXPECT_EQ(r.status, 2);
            const std::vector<std::string> lines = r.errLines();
            ASSERT_EQ(lines.size(), 1u) << r.err;
            EXPECT_TRUE(lines[0].starts_with("dimple: error: " + file + where)) << lines[0];
            EXPECT_EQ(r.out, "");
            EXPECT_EQ(out.entries(), std::vector<std::string>{});
        }
    }
    const ProcessResult draco2 = runDimple({"render", "--scene", in.file("draco.glb"), "--out", out.file("x.png")});
    EXPECT_NE(draco2.err.find("KHR_draco_mesh_compression is not supported"), std::string::npos) << draco2.err;
}

// Two cameras, one looking up into the sky's top colour and one down into
// its bottom colour, far from the box: the corner pixel says which looks.
TEST_F(GltfCli, CameraIndexPicksTheFilesCamera) {
    GltfBuilder b;
    b.addRootNode({{"mesh", addBoxMesh(b, glm::vec3(1.0f))}});
    const float s = std::sin(0.5f), c = std::cos(0.5f); // 60 degrees about +X (half-angle 30): up; its inverse: down
    addCamera(b, 0.8f, {0, 0, 10}, {s, 0, 0, c});
    addCamera(b, 0.8f, {0, 0, -10}, {-s, 0, 0, c});
    b.write(in.file("two.glb"), true);
    const auto corner = [this](const std::vector<std::string>& extra) {
        std::vector<std::string> args = {"render", "--scene", in.file("two.glb"), "--out", out.file("c.png"),
                                         "--size", "64x36"};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult r = runDimple(args);
        EXPECT_EQ(r.status, 0) << r.err;
        return glm::ivec3(readRgbPng(out.file("c.png")).at(0, 0));
    };
    // The demo's sky: top (0.35, 0.55, 0.9), bottom (0.9, 0.9, 0.85), sRGB.
    const glm::ivec3 first = corner({}), up = corner({"--camera-index", "0"}), down = corner({"--camera-index", "1"});
    EXPECT_EQ(first, up) << "the first camera unless told";
    // The corner looks 40 degrees off the view, so each is a mix, but far apart.
    EXPECT_LT(up.r, up.b - 60) << "blue: toward the sky's top";
    EXPECT_GT(down.r, down.b - 30) << "pale: toward the sky's bottom";
    EXPECT_GT(down.r, up.r + 60);

    const ProcessResult past =
        runDimple({"render", "--scene", in.file("two.glb"), "--out", out.file("x.png"), "--camera-index", "2"});
    EXPECT_EQ(past.status, 2);
    EXPECT_EQ(past.err,
              "dimple: error: --camera-index 2: " + in.file("two.glb") + " has 2 perspective cameras, 0 to 1\n");
    std::ofstream(in.file("scene.json")) << "{}";
    for (const std::vector<std::string>& scene :
         {std::vector<std::string>{"--scene", in.file("scene.json")}, std::vector<std::string>{}}) {
        std::vector<std::string> args = {"render", "--out", out.file("x.png"), "--camera-index", "0"};
        args.insert(args.end(), scene.begin(), scene.end());
        const ProcessResult r = runDimple(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("--camera-index picks one of a glTF file's cameras"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(out.file("x.png")));
}

// What a file holds and dimple ignores is said once per file, however many
// objects place it.
TEST_F(GltfCli, AFileNamedTwiceInASceneWarnsOnce) {
    GltfBuilder b;
    const int node = b.addRootNode({{"mesh", addBoxMesh(b, glm::vec3(1.0f))}});
    const int times = b.addAccessor(std::vector<float>{0, 1}, "SCALAR", kGlFloat);
    const int moves = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0}, "VEC3", kGlFloat);
    nlohmann::json animation;
    animation["samplers"] = nlohmann::json::array({{{"input", times}, {"output", moves}}});
    animation["channels"] =
        nlohmann::json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}});
    b.json["animations"] = nlohmann::json::array({animation});
    b.write(in.file("moving.gltf"), false);
    std::ofstream(in.file("scene.json")) << R"({"objects": [{"type": "gltf", "path": "moving.gltf"},
        {"type": "gltf", "path": "./moving.gltf", "position": [2, 0, 0]}, {"type": "plane"}]})";
    const ProcessResult r =
        runDimple({"render", "--scene", in.file("scene.json"), "--out", out.file("x.png"), "--size", "64x36"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "dimple: warning: " + in.file("moving.gltf") + ": ignored: 1 animation\n");
}

} // namespace
} // namespace dimple::test
