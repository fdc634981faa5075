// --mirror-mesh as a person types it: a file that cannot be a mirror is one
// line and status 2 for every command, with nothing written.

#include "cli/cli_fixture.h"
#include "support/mirror_shapes.h"
#include "support/temp_dir.h"

namespace dimple::test {
namespace {

TEST(MirrorMeshCli, AFileThatCannotBeAMirrorIsOneErrorLineAndStatusTwoWritingNothing) {
    TempDir in, out;
    GltfBuilder bare;
    bare.addRootNode({{"name", "Bare"}, {"mesh", addMirrorMesh(bare, uvSphere(1.0f, 8, 4), {false, false})}});
    bare.write(in.file("bare.glb"), true);
    const struct {
        std::string argument, says;
    } cases[] = {{in.file("bare.glb"), "has no TEXCOORD_0"},
                 {in.file("bare.glb") + ":Elsewhere", R"(node "Elsewhere" does not exist)"}};
    for (const auto& [argument, says] : cases) {
        const std::vector<std::vector<std::string>> commands = {
            {"render", "--mirror-mesh", argument, "--out", out.file("x.png")},
            {"bench", "--mirror-mesh", argument, "--frames", "1"},
            {"--mirror-mesh", argument, "--screenshot", out.file("x.png")}};
        for (const std::vector<std::string>& args : commands) {
            SCOPED_TRACE(args[0] + " " + argument);
            const ProcessResult r = runDimple(args);
            EXPECT_EQ(r.status, 2);
            const std::vector<std::string> lines = r.errLines();
            ASSERT_EQ(lines.size(), 1u) << r.err;
            EXPECT_TRUE(lines[0].starts_with("dimple: error: --mirror-mesh: " + in.file("bare.glb"))) << lines[0];
            EXPECT_NE(lines[0].find(says), std::string::npos) << lines[0];
            EXPECT_EQ(out.entries(), std::vector<std::string>{});
        }
    }
}

} // namespace
} // namespace dimple::test
