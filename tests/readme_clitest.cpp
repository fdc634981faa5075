// README.md runs as written: every ```json block loads as a scene and every
// ```sh block runs, each in a sandbox that stands in for the repository
// (tests/readme/: the commands that must not run here are checked instead).
// Blocks tagged ```text (synopses, diagrams, sample output) are not run, and
// a block with no tag or another one fails, so none is skipped unseen.

#include "cli/cli_fixture.h"
#include "support/markdown.h"
#include "support/source_tree.h"
#include "support/temp_dir.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

namespace dimple::test {
namespace {

namespace fs = std::filesystem;

std::vector<CodeBlock> readmeBlocks(const std::string& language) {
    std::vector<CodeBlock> blocks;
    for (CodeBlock& b : codeBlocks(readText(sourcePath("README.md"))))
        if (b.language == language) blocks.push_back(std::move(b));
    return blocks;
}

std::string where(const CodeBlock& b) {
    return "README.md:" + std::to_string(b.line) + ": the ```" + b.language + " block";
}

// The repository as a block sees it: build/release/ and bin/ hold dimple
// (tests/readme/dimple, which shrinks what it draws) and the test binaries,
// scenes/ and assets/ are copies, docs/ is empty, and every script is
// tests/readme/not-run. A block that writes docs/demo.png writes here.
class Sandbox {
public:
    Sandbox() {
        for (const char* d : {"build/release/tests", "build/release/bench", "bin", "docs", "home", "scripts"})
            fs::create_directories(root(d));
        for (const char* d : {"scenes", "assets"}) fs::copy(sourcePath(d), root(d), fs::copy_options::recursive);
        const std::string dimple = sourcePath("tests/readme/dimple"), notRun = sourcePath("tests/readme/not-run");
        fs::create_symlink(dimple, root("build/release/dimple"));
        fs::create_symlink(dimple, root("bin/dimple"));
        fs::create_symlink(notRun, root("bin/ctest"));
        fs::create_symlink(notRun, root("build/release/bench/dimple_microbench"));
        for (const char* t : {"dimple_tests", "dimple_gltests", "dimple_clitests"})
            fs::create_symlink(std::string(DIMPLE_BUILD_DIR) + "/tests/" + t, root("build/release/tests") / t);
        for (const fs::directory_entry& script : fs::directory_iterator(sourcePath("scripts")))
            fs::create_symlink(notRun, root("scripts") / script.path().filename());
    }

    // The block, with bash -e -o pipefail in the sandbox's root (for two
    // minutes at most: a block that hangs fails, status 124), the
    // display variables unset (a bare `dimple` renders headless) and
    // settings and autosaves kept in the sandbox's home.
    ProcessResult run(const std::string& script) const {
        const std::string file = root("home/block.sh").string(), home = root("home").string();
        std::ofstream(file, std::ios::binary) << script;
        const char* path = std::getenv("PATH");
        return runProcess(
            {"env", "HOME=" + home, "XDG_CONFIG_HOME=" + home + "/.config", "XDG_STATE_HOME=" + home + "/.local/state",
             "PATH=" + root("bin").string() + ":" + (path ? path : "/usr/bin:/bin"), "DIMPLE_SANDBOX=" + dir_.path(),
             "DIMPLE_SOURCE_DIR=" + sourcePath(""), "DIMPLE_BUILD_DIR=" DIMPLE_BUILD_DIR, "DIMPLE_BIN=" DIMPLE_BIN,
             "bash", "-eo", "pipefail", file},
            {dir_.path(), kDisplayVariables});
    }

private:
    fs::path root(const std::string& relative) const { return fs::path(dir_.path()) / relative; }
    TempDir dir_;
};

std::map<std::string, fs::file_time_type> docsTimes() {
    std::map<std::string, fs::file_time_type> times;
    for (const fs::directory_entry& f : fs::directory_iterator(sourcePath("docs")))
        times[f.path().string()] = f.last_write_time();
    return times;
}

TEST(Readme, EveryCodeBlockSaysWhetherItRuns) {
    const std::vector<CodeBlock> blocks = codeBlocks(readText(sourcePath("README.md")));
    ASSERT_FALSE(blocks.empty()) << "no code blocks read from " << sourcePath("README.md");
    for (const CodeBlock& b : blocks)
        EXPECT_TRUE(b.language == "sh" || b.language == "json" || b.language == "text")
            << where(b) << ": tag it sh (run by bash), json (loaded as a scene) or text (not run)";
}

TEST(Readme, EveryJsonBlockLoadsAsAScene) {
    const std::vector<CodeBlock> blocks = readmeBlocks("json");
    ASSERT_FALSE(blocks.empty()) << "README.md has no ```json block";
    for (const CodeBlock& b : blocks) {
        // As a reader would: saved to a file of its own in an empty folder.
        const TempDir dir;
        std::ofstream(dir.file("scene.json"), std::ios::binary) << b.text;
        const ProcessResult r =
            runDimple({"render", "--scene", "scene.json", "--out", "out.png", "--size", "64x36"}, dir.path());
        EXPECT_EQ(r.status, 0) << where(b) << " does not load as a scene:\n" << r.err;
        EXPECT_EQ(r.err, "") << where(b);
        EXPECT_EQ(readRgbPng(dir.file("out.png")).width, 64) << where(b);
    }
}

// One test per block, named by its section and place in it, so that ctest
// runs them side by side and a failure names the block. README.md is a
// dependency of this file (tests/CMakeLists.txt): an edit to it rebuilds the
// list.
class ReadmeShellBlock : public ::testing::TestWithParam<CodeBlock> {};

TEST_P(ReadmeShellBlock, Runs) {
    const CodeBlock& b = GetParam();
    const auto docsBefore = docsTimes();
    const Sandbox sandbox;
    const ProcessResult r = sandbox.run(b.text);
    EXPECT_EQ(r.status, 0) << where(b) << " failed:\n" << b.text << "stderr:\n" << r.err << "stdout:\n" << r.out;
    EXPECT_EQ(docsTimes(), docsBefore) << where(b) << " wrote into the repository's docs/, not the sandbox's";
}

TEST(Readme, HasShellBlocks) { EXPECT_FALSE(readmeBlocks("sh").empty()) << "README.md has no ```sh block"; }

// Shooting_2: the second ```sh block under "## Shooting"; Top_1 above the first heading.
std::vector<std::string> blockNames(const std::vector<CodeBlock>& blocks) {
    std::vector<std::string> names;
    std::map<std::string, int> perSection;
    for (const CodeBlock& b : blocks) {
        std::string name = b.section.empty() ? "Top" : b.section;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        names.push_back(name + "_" + std::to_string(++perSection[name]));
    }
    return names;
}

INSTANTIATE_TEST_SUITE_P(Blocks, ReadmeShellBlock, ::testing::ValuesIn(readmeBlocks("sh")),
                         [](const auto& info) { return blockNames(readmeBlocks("sh"))[info.index]; });

} // namespace
} // namespace dimple::test
