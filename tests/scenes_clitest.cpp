// Every scene in scenes/ still loads and renders, so a scene that the parser
// stops accepting fails here rather than in a newcomer's first hour, and each
// has its picture in the README's "Example scenes".

#include "cli/cli_fixture.h"
#include "support/markdown.h"
#include "support/source_tree.h"
#include "support/temp_dir.h"

#include <filesystem>

namespace dimple::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> exampleScenes() {
    std::vector<fs::path> scenes;
    for (const fs::directory_entry& f : fs::directory_iterator(sourcePath("scenes")))
        if (f.path().extension() == ".json") scenes.push_back(f.path());
    return scenes;
}

TEST(ExampleScenes, EachRenders) {
    const std::vector<fs::path> scenes = exampleScenes();
    ASSERT_GE(scenes.size(), 4u) << "the README promises at least four example scenes";
    for (const fs::path& scene : scenes) {
        const TempDir out;
        // --time 1: orbits move, so an orbit that cannot be placed shows too.
        const ProcessResult r = runDimple(
            {"render", "--scene", scene.string(), "--out", out.file("s.png"), "--size", "64x36", "--time", "1"});
        EXPECT_EQ(r.status, 0) << scene << ":\n" << r.err;
        EXPECT_EQ(r.err, "") << scene;
        const RgbImage image = readRgbPng(out.file("s.png"));
        EXPECT_EQ(image.width, 64) << scene;
        EXPECT_EQ(image.height, 36) << scene;
    }
}

TEST(ExampleScenes, EachHasItsPictureInTheReadme) {
    const std::string section = test::section(readText(sourcePath("README.md")), "## Example scenes");
    ASSERT_FALSE(section.empty()) << "README.md has no \"## Example scenes\" section";
    for (const fs::path& scene : exampleScenes()) {
        const std::string picture = "docs/scene-" + scene.stem().string() + ".png";
        EXPECT_NE(section.find("](" + picture + ")"), std::string::npos)
            << scene.filename() << " has no picture " << picture << " in README.md's Example scenes";
        EXPECT_TRUE(fs::is_regular_file(sourcePath(picture))) << picture << " is missing";
        EXPECT_NE(section.find("`scenes/" + scene.filename().string() + "`"), std::string::npos)
            << scene.filename() << " has no line in README.md's Example scenes";
    }
}

} // namespace
} // namespace dimple::test
