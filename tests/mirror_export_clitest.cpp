// --save-gltf: the mirror, dented, as a glTF binary that other tools load.
// The Khronos glTF Validator (scripts/validate-gltf.js) finds no error in
// it, and the file brought back as --mirror-mesh draws the same picture.

#include "cli/cli_fixture.h"
#include "support/mirror_shapes.h"
#include "support/source_tree.h"
#include "support/temp_dir.h"

#include <filesystem>

namespace dimple::test {
namespace {

// Zero errors from the validator, or a skip where node is not installed
// (CI has it; scripts/setup installs the validator itself).
void expectValid(const std::string& file) {
    if (!onPath("node")) GTEST_SKIP() << "node is not installed: the glTF Validator cannot run";
    const ProcessResult r = runProcess({"node", sourcePath("scripts/validate-gltf.js"), file});
    ASSERT_NE(r.status, 2) << "the validator is not installed: run scripts/setup\n" << r.err;
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find(": 0 errors"), std::string::npos) << r.out;
}

// Share of pixels whose channels all lie within `levels` of each other.
double sharedWithin(const RgbImage& a, const RgbImage& b, int levels) {
    std::size_t close = 0, n = std::size_t(a.width) * std::size_t(a.height);
    for (std::size_t i = 0; i < n; ++i) {
        bool same = true;
        for (std::size_t c = 0; c < 3; ++c)
            same = same && std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c])) <= levels;
        close += same;
    }
    return double(close) / double(n);
}

TEST(MirrorExportCli, ADentedMeshExportsValidAndComesBackAsTheSamePicture) {
    TempDir in, out;
    GltfBuilder b;
    b.addRootNode(
        {{"name", "Box"},
         {"mesh", addMirrorMesh(b, roundedBox(glm::vec3(1.4f), 0.4f, 12), {.texcoords = true, .tangents = false})},
         {"translation", {0.0f, 1.0f, 0.0f}}});
    b.write(in.file("box.glb"), true);
    const std::vector<std::string> view = {"--size", "320x180", "--crater-radius", "0.3", "--crater-depth", "0.06"};
    std::vector<std::string> first = {"render",
                                      "--mirror-mesh",
                                      in.file("box.glb"),
                                      "--crater",
                                      "0,0.3,1",
                                      "--crater",
                                      "1,0,1",
                                      "--out",
                                      out.file("before.png"),
                                      "--save-gltf",
                                      out.file("dented.glb")};
    first.insert(first.end(), view.begin(), view.end());
    const ProcessResult made = runDimple(first);
    ASSERT_EQ(made.status, 0) << made.err;
    expectValid(out.file("dented.glb"));

    std::vector<std::string> again = {"render", "--mirror-mesh", out.file("dented.glb"), "--out",
                                      out.file("after.png")};
    again.insert(again.end(), view.begin(), view.end());
    const ProcessResult back = runDimple(again);
    ASSERT_EQ(back.status, 0) << back.err;
    // The map went to 8 bits a channel: a normal moves by up to 1/255 of
    // its range, a reflection by twice that, and inside the craters' steep
    // slopes that moves reflected edges (checker, boxes: full-contrast
    // steps) by a pixel. Measured: 99.4% of pixels within 2 levels, 99.99%
    // within 128; the rest are those edges.
    const RgbImage before = readRgbPng(out.file("before.png")), after = readRgbPng(out.file("after.png"));
    EXPECT_GT(sharedWithin(before, after, 2), 0.99);
    EXPECT_GT(sharedWithin(before, after, 128), 0.999);
}

TEST(MirrorExportCli, TheSphereExportsItsMeshAndABadNameWritesNothing) {
    TempDir out;
    const ProcessResult made = runDimple({"render", "--size", "160x90", "--crater", "0,0,1", "--out",
                                          out.file("sphere.png"), "--save-gltf", out.file("sphere.glb")});
    ASSERT_EQ(made.status, 0) << made.err;
    expectValid(out.file("sphere.glb"));
    const ProcessResult back = runDimple(
        {"render", "--size", "160x90", "--mirror-mesh", out.file("sphere.glb"), "--out", out.file("back.png")});
    EXPECT_EQ(back.status, 0) << back.err;

    // The window takes the flag too; without a display it renders headless and exports.
    const ProcessResult window =
        runDimple({"--size", "160x90", "--screenshot", out.file("shot.png"), "--save-gltf", out.file("window.glb")});
    EXPECT_EQ(window.status, 0) << window.err;
    expectValid(out.file("window.glb"));

    TempDir empty;
    const ProcessResult bad =
        runDimple({"render", "--out", empty.file("x.png"), "--save-gltf", empty.file("mirror.gltf")});
    EXPECT_EQ(bad.status, 2);
    ASSERT_EQ(bad.errLines().size(), 1u) << bad.err;
    EXPECT_NE(bad.err.find("--save-gltf takes a .glb name"), std::string::npos) << bad.err;
    EXPECT_EQ(empty.entries(), std::vector<std::string>{});
}

TEST(MirrorExportCli, CtrlGInTheWindowExportsToTheNamedFileAndOnlyThere) {
    ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb;
    TempDir work;
    const ProcessResult named = runInWindow(
        {"--frames", "4", "--size", "160x90", "--save-gltf", work.file("mirror.glb")}, work.path(), "Ctrl+G@2");
    ASSERT_EQ(named.status, 0) << named.err;
    EXPECT_NE(named.out.find("exported the mirror to " + work.file("mirror.glb")), std::string::npos) << named.out;
    expectValid(work.file("mirror.glb"));

    TempDir unnamed;
    const ProcessResult none = runInWindow({"--frames", "4", "--size", "160x90"}, unnamed.path(), "Ctrl+G@2");
    EXPECT_EQ(none.status, 0) << none.err;
    EXPECT_NE(none.err.find("start dimple with --save-gltf"), std::string::npos) << none.err;
    for (const std::string& entry : unnamed.entries()) EXPECT_FALSE(entry.ends_with(".glb")) << entry;
}

} // namespace
} // namespace dimple::test
