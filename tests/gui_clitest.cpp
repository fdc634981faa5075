// The window as a person meets it, on a virtual X server: Tab and F1 put the
// panel and the help on screen, settings survive a restart, a corrupt
// settings file is shrugged off, and dropped files load. Keys and drops come
// from DIMPLE_TEST_EVENTS (src/app/test_events.h), which joins them to the
// input of the frames it names.

#include "cli/cli_fixture.h"
#include "support/gltf_shapes.h"
#include "support/map_compare.h"
#include "support/temp_dir.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace dimple::test {
namespace {

class Gui : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb; }

    // Settings live in dir/config, never in the developer's own home.
    ProcessResult run(const std::vector<std::string>& args, const std::string& events = {}) {
        std::vector<std::string> argv = {"--frames", "6", "--screenshot", shot};
        argv.insert(argv.end(), args.begin(), args.end());
        return runInWindow(argv, dir.path(), events);
    }

    std::string settingsPath() const { return dir.file("config/dimple/settings.json"); }
    nlohmann::json storedSettings() const {
        std::ifstream in(settingsPath());
        std::stringstream text;
        text << in.rdbuf();
        return nlohmann::json::parse(text.str(), nullptr, false);
    }

    TempDir dir;
    const std::string shot = dir.file("shot.png");
};

// ImGui's dark windows over the light sky: the share of a box's pixels that
// are dark (every channel under 70; the sky's darkest is well above).
double darkShare(const RgbImage& image, int x0, int y0, int x1, int y1) {
    int dark = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) dark += glm::all(glm::lessThan(glm::ivec3(image.at(x, y)), glm::ivec3(70)));
    return double(dark) / double((x1 - x0) * (y1 - y0));
}

// The panel opens at the top left; the help is centred. Both boxes are sky
// in the default view.
double panelShare(const RgbImage& image) { return darkShare(image, 20, 30, 300, 100); }
double helpShare(const RgbImage& image) { return darkShare(image, 400, 30, 540, 100); }

TEST_F(Gui, TabShowsThePanelAndF1TheHelp) {
    const std::vector<std::string> size = {"--size", "640x360"};
    ASSERT_EQ(run(size).status, 0);
    const RgbImage plain = readRgbPng(shot);
    ASSERT_EQ(run(size, "Tab@2").status, 0);
    const RgbImage panel = readRgbPng(shot);
    std::filesystem::remove_all(dir.file("config")); // the panel would open again
    ASSERT_EQ(run(size, "F1@2").status, 0);
    const RgbImage help = readRgbPng(shot);
    ASSERT_EQ(plain.width, 640);
    // Mostly window background, less the text drawn on it.
    EXPECT_LT(panelShare(plain), 0.05);
    EXPECT_LT(helpShare(plain), 0.05);
    EXPECT_GT(panelShare(panel), 0.5);
    EXPECT_LT(helpShare(panel), 0.05);
    EXPECT_GT(helpShare(help), 0.5);
}

TEST_F(Gui, SettingsWrittenOnExitAreReadOnTheNextStartAndFlagsWin) {
    // The resize stands for the person dragging the window's edge.
    ASSERT_EQ(run({"--size", "320x200"}, "Tab@1,Plus@2,resize=400x300@3").status, 0);
    nlohmann::json stored = storedSettings();
    ASSERT_TRUE(stored.is_object()) << "no settings.json written";
    EXPECT_EQ(stored["panel_open"], true);
    EXPECT_EQ(stored["window_size"], nlohmann::json::array({400, 300}));
    // One '+' grows the default 0.15 m crater by 1.25.
    EXPECT_NEAR(stored["crater_radius"].get<double>(), 0.1875, 1e-4);

    const ProcessResult again = run({});
    ASSERT_EQ(again.status, 0) << again.err;
    const RgbImage restored = readRgbPng(shot);
    EXPECT_EQ(restored.width, 400);
    EXPECT_EQ(restored.height, 300);
    EXPECT_GT(panelShare(restored), 0.5) << "the panel is open again";
    EXPECT_NEAR(storedSettings()["crater_radius"].get<double>(), 0.1875, 1e-4);

    ASSERT_EQ(run({"--size", "320x200", "--crater-radius", "0.3"}).status, 0);
    EXPECT_EQ(readRgbPng(shot).width, 320);
    EXPECT_EQ(storedSettings()["window_size"], nlohmann::json::array({400, 300})) << "a one-off --size is not kept";
    EXPECT_NEAR(storedSettings()["crater_radius"].get<double>(), 0.3, 1e-4);
    // Only the flag given wins: the '+' made the depth 0.05 m, and it stays.
    EXPECT_NEAR(storedSettings()["crater_depth"].get<double>(), 0.05, 1e-4);
}

// Settings from a larger screen, or a place off this one: the window opens
// on the screen, and the file keeps what the person chose. Xvfb has no
// window manager, so no panels: its work area is the whole 1280x800 screen.
TEST_F(Gui, ARememberedSizeAndPlaceAreKeptOnTheScreen) {
    std::filesystem::create_directories(dir.file("config/dimple"));
    std::ofstream(settingsPath()) << R"({"window_size": [8000, 8000], "window_pos": [5000, -300]})";
    ASSERT_EQ(run({}).status, 0);
    const RgbImage big = readRgbPng(shot);
    EXPECT_EQ(big.width, 1280);
    EXPECT_EQ(big.height, 800);
    EXPECT_EQ(storedSettings()["window_pos"], nlohmann::json::array({0, 0}));
    EXPECT_EQ(storedSettings()["window_size"], nlohmann::json::array({8000, 8000})) << "not resized: left as it was";

    std::ofstream(settingsPath()) << R"({"window_size": [640, 360], "window_pos": [5000, 5000]})";
    ASSERT_EQ(run({}).status, 0);
    EXPECT_EQ(readRgbPng(shot).width, 640);
    EXPECT_EQ(storedSettings()["window_pos"], nlohmann::json::array({1280 - 640, 800 - 360})) << "flush at the corner";
}

TEST_F(Gui, ACorruptSettingsFileIsIgnoredWithAWarning) {
    std::filesystem::create_directories(dir.file("config/dimple"));
    std::ofstream(settingsPath()) << "{ \"panel_open\": tru";
    const ProcessResult r = run({"--size", "640x360"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> lines = r.errLines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_TRUE(lines[0].starts_with("dimple: warning: " + settingsPath() + ": not valid settings: ")) << lines[0];
    EXPECT_EQ(lines[0].find("json.exception"), std::string::npos) << "the library's own tag: " << lines[0];
    EXPECT_LT(panelShare(readRgbPng(shot)), 0.05) << "the defaults: no panel";
    EXPECT_TRUE(storedSettings().is_object()) << "replaced by good settings on exit";
}

TEST_F(Gui, ADroppedSceneLoadsAndABadDropChangesNothing) {
    std::ofstream(dir.file("red.json")) << R"({"sky": {"top": [1, 0, 0], "bottom": [1, 0, 0]}})";
    std::ofstream(dir.file("broken.png")) << "not a png";
    const ProcessResult bad = run({"--size", "320x200"}, "drop=" + dir.file("broken.png") + "@2");
    ASSERT_EQ(bad.status, 0) << bad.err;
    EXPECT_NE(bad.err.find("dimple: error: " + dir.file("broken.png")), std::string::npos) << bad.err;
    const glm::ivec3 sky(readRgbPng(shot).at(0, 0));
    EXPECT_GT(sky.b, 100) << "still the demo's blue sky";

    const ProcessResult good = run({"--size", "320x200"}, "drop=" + dir.file("red.json") + "@2");
    ASSERT_EQ(good.status, 0) << good.err;
    EXPECT_NE(good.out.find("loaded the scene " + dir.file("red.json")), std::string::npos) << good.out;
    const glm::ivec3 red(readRgbPng(shot).at(0, 0));
    // sRGB of linear 1,0,0.
    EXPECT_GT(red.r, 240);
    EXPECT_LT(red.b, 15);
    EXPECT_EQ(storedSettings()["last_scene"], dir.file("red.json"));
}

TEST_F(Gui, ADroppedNormalMapLoads) {
    const std::string map = dir.file("dented.png");
    const std::vector<std::string> crater = {"--crater", "0,0,1", "--crater-radius", "0.4", "--size", "320x200"};
    std::vector<std::string> render = {"render", "--out", dir.file("still.png"), "--save-normal-map", map};
    render.insert(render.end(), crater.begin(), crater.end());
    ASSERT_EQ(runDimple(render).status, 0);
    const ProcessResult r = run({"--size", "320x200"}, "drop=" + map + "@2");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("loaded the normal map " + map), std::string::npos) << r.out;
    // The dent shows where the headless render put it: the ball's middle
    // agrees within a few levels (real time moves the orbiting objects).
    const RgbImage a = readRgbPng(shot), b = readRgbPng(dir.file("still.png"));
    const MiddleAgreement m = compareMiddle(a, b);
    EXPECT_GT(m.agree, m.compared * 9 / 10);
    EXPECT_EQ(storedSettings()["last_normal_map"], map);
}

// Dents nobody saved: kept in the state folder when the window closes, put
// back on the next start, and gone once the map is saved.
TEST_F(Gui, UnsavedDentsAreKeptOnQuitAndComeBackOnTheNextStart) {
    const std::string map = dir.file("normal_map.png");
    // Wide enough to show around the crosshair, which compareMiddle leaves out.
    const std::vector<std::string> args = {"--size", "320x200", "--crater-radius", "0.4"};
    ASSERT_EQ(run(args).status, 0);
    const RgbImage plain = readRgbPng(shot);
    const ProcessResult dent = run(args, "Space@2");
    ASSERT_EQ(dent.status, 0) << dent.err;
    const std::vector<std::string> autosaves = autosavesIn(dir.path());
    ASSERT_EQ(autosaves.size(), 1u);
    const std::string autosave = autosaves[0];
    EXPECT_NE(dent.out.find("unsaved edits kept in " + autosave), std::string::npos) << dent.out;
    EXPECT_FALSE(std::filesystem::exists(map)) << "only Ctrl+S writes the map";
    EXPECT_FALSE(std::filesystem::exists(dir.file("normal_map.autosave.png"))) << "not in the current directory";
    const RgbImage dented = readRgbPng(shot);
    const Result<NormalMapImage> kept = loadNormalMap(autosave, 16384);
    ASSERT_TRUE(kept) << kept.error().message;
    EXPECT_GT(changedTexels(*kept, flatNormalMap(kept->width, kept->height)), 1000) << "the dent is in it";

    const ProcessResult back = run(args, "Ctrl+S@4");
    ASSERT_EQ(back.status, 0) << back.err;
    EXPECT_NE(back.out.find("restored unsaved edits from " + autosave), std::string::npos) << back.out;
    // The restored dent is where it was: the ball's middle agrees within a
    // few levels (real time moves the orbiting objects a little), and not
    // with the undented ball.
    const MiddleAgreement m = compareMiddle(readRgbPng(shot), dented, &plain);
    EXPECT_GT(m.agree, m.compared * 9 / 10);
    EXPECT_LT(m.likePlain, m.compared / 4);
    // Saved, the map holds what the autosave held, and the autosave has
    // nothing left to keep.
    EXPECT_EQ(autosavesIn(dir.path()), std::vector<std::string>{});
    const Result<NormalMapImage> saved = loadNormalMap(map, 16384);
    ASSERT_TRUE(saved) << saved.error().message;
    EXPECT_LT(largestTexelDifference(*kept, *saved), 1e-3f);
    const ProcessResult again = run({"--size", "320x200", "--normal-map", map});
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(again.out.find("restored"), std::string::npos) << again.out;
}

// Taking the restore off is not letting go of it: the autosave stays until
// the map is saved.
TEST_F(Gui, TakingTheRestoredDentsOffKeepsTheAutosaveUntilASave) {
    ASSERT_EQ(run({"--size", "320x200"}, "Space@2").status, 0);
    ASSERT_EQ(autosavesIn(dir.path()).size(), 1u);
    const std::string autosave = autosavesIn(dir.path())[0];
    const std::vector<std::uint8_t> kept = readFileBytes(autosave);
    const ProcessResult undone = run({"--size", "320x200"}, "Ctrl+Z@3");
    ASSERT_EQ(undone.status, 0) << undone.err;
    EXPECT_EQ(readFileBytes(autosave), kept);
    const ProcessResult saved = run({"--size", "320x200"}, "Ctrl+Z@3,Ctrl+S@4");
    ASSERT_EQ(saved.status, 0) << saved.err;
    EXPECT_FALSE(std::filesystem::exists(autosave));
    EXPECT_TRUE(std::filesystem::exists(dir.file("normal_map.png")));
}

// --save-normal-map sends two maps' saves to one file: each map's dents are
// kept under its own origin, so neither blocks the other.
TEST_F(Gui, TwoMapsSavedToTheSameFileKeepTheirDentsApart) {
    const std::string other = dir.file("other.png"), out = dir.file("out.png");
    ASSERT_EQ(runDimple({"render", "--out", dir.file("still.png"), "--size", "64x64", "--crater", "0,1,0",
                         "--save-normal-map", other})
                  .status,
              0);
    const ProcessResult r =
        run({"--size", "320x200", "--save-normal-map", out}, "Space@2,drop=" + other + "@3,Space@4");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_NE(r.out.find("loaded the normal map " + other), std::string::npos) << r.out;
    const std::vector<std::string> autosaves = autosavesIn(dir.path());
    ASSERT_EQ(autosaves.size(), 2u) << "the flat map's and other.png's";
    for (const std::string& autosave : autosaves)
        EXPECT_NE(r.out.find("unsaved edits kept in " + autosave), std::string::npos) << r.out;
}

TEST_F(Gui, AnAutosaveThatCannotBeReadIsLeftAloneAndTheQuitSaysTheDentsAreLost) {
    // In the old place, beside the map: moved to the state folder, and then
    // found unreadable there.
    std::ofstream(dir.file("normal_map.autosave.png")) << "not a png";
    const ProcessResult r = run({"--size", "320x200"}, "Space@2");
    EXPECT_EQ(r.status, 2) << "a scripted run cannot ask, so it says so in its status";
    ASSERT_EQ(autosavesIn(dir.path()).size(), 1u);
    const std::string autosave = autosavesIn(dir.path())[0];
    EXPECT_NE(r.err.find("dimple: error: " + autosave), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Ctrl+D"), std::string::npos) << "says what can be done: " << r.err;
    EXPECT_NE(r.err.find("unsaved edits dropped"), std::string::npos) << r.err;
    EXPECT_EQ(readFileBytes(autosave), std::vector<std::uint8_t>({'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g'}));
}

TEST_F(Gui, DroppingAMapKeepsTheDentsOfTheOneItReplaces) {
    const std::string other = dir.file("other.png");
    ASSERT_EQ(
        runDimple({"render", "--out", dir.file("still.png"), "--size", "64x64", "--save-normal-map", other}).status, 0);
    const ProcessResult r = run({"--size", "320x200"}, "Space@2,drop=" + other + "@3");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> autosaves = autosavesIn(dir.path());
    ASSERT_EQ(autosaves.size(), 1u) << "the new map has no edits yet";
    EXPECT_NE(r.out.find("unsaved edits kept in " + autosaves[0]), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("loaded the normal map " + other), std::string::npos) << r.out;
}

// A glTF dropped on the window is the new world around the same ball: the
// dent made before it stays, and so does the history that takes it off. The
// ball moves to the file's view (off the crosshair), so a press after the
// drop misses; a broken file changes nothing, and the press still lands.
TEST_F(Gui, ADroppedGltfBecomesTheWorldAndTheBallKeepsItsDents) {
    GltfBuilder b;
    b.addRootNode({{"mesh", addBoxMesh(b, glm::vec3(1.0f))}});
    const std::string box = dir.file("box.glb"), broken = dir.file("broken.glb");
    b.write(box, true);
    std::ofstream(broken, std::ios::binary) << "glTF but not really";
    const auto savedMap = [this](const std::string& events, const std::string& name) {
        const ProcessResult r = run({"--size", "320x200", "--save-normal-map", dir.file(name)}, events);
        EXPECT_EQ(r.status, 0) << r.err;
        Result<NormalMapImage> map = loadNormalMap(dir.file(name), 16384);
        EXPECT_TRUE(map) << name << ": " << (map ? "" : map.error().message);
        return std::make_pair(r, map ? std::move(map).value() : NormalMapImage{});
    };
    const auto [plain, oneDent] = savedMap("Space@2,Ctrl+S@3", "one.png");
    const NormalMapImage flat = flatNormalMap(oneDent.width, oneDent.height);
    ASSERT_GT(changedTexels(oneDent, flat), 1000) << "the press dents the demo's ball";

    const auto [dropped, kept] = savedMap("Space@2,drop=" + box + "@3,Space@4,Ctrl+S@5", "kept.png");
    EXPECT_NE(dropped.out.find("loaded the scene " + box), std::string::npos) << dropped.out;
    EXPECT_EQ(dropped.err, "");
    // 16-bit PNGs of the same texels: see map_compare.h.
    EXPECT_LT(largestTexelDifference(kept, oneDent), 1e-3f) << "the dent kept, and no second one";

    const auto [undone, undoneMap] = savedMap("Space@2,drop=" + box + "@3,Ctrl+Z@4,Ctrl+S@5", "undone.png");
    EXPECT_LT(largestTexelDifference(undoneMap, flat), 1e-3f) << "the dent's undo survives the drop";

    const auto [bad, badMap] = savedMap("drop=" + broken + "@2,Space@3,Ctrl+S@4", "bad.png");
    EXPECT_NE(bad.err.find("dimple: error: " + broken + ": GLB: "), std::string::npos) << bad.err;
    EXPECT_EQ(bad.out.find("loaded the scene"), std::string::npos) << bad.out;
    EXPECT_LT(largestTexelDifference(badMap, oneDent), 1e-3f) << "the ball still under the crosshair";
}

} // namespace
} // namespace dimple::test
