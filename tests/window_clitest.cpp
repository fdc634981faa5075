// The real window, on a virtual X server: it opens where a display exists,
// shows the same scene as the headless renderer, and checks its input like
// the headless commands do.

#include "cli/cli_fixture.h"
#include "support/temp_dir.h"

#include <cstdlib>
#include <filesystem>

namespace dimple::test {
namespace {

// The share of pixels whose channels all lie within `levels` of the other image's.
double shareWithin(const RgbImage& a, const RgbImage& b, int levels) {
    int close = 0;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
        bool near = true;
        for (std::size_t c = 0; c < 3; ++c) near = near && std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])) <= levels;
        close += near;
    }
    return double(close) / double(a.width * a.height);
}

struct Agreement {
    double mirror, rest; // the share of each whose pixels agree
};

// The mirror is a few percent of the frame: agreeing on the whole frame
// would pass a black or stale one. So the pixels the mirror covers (from a
// render of the normals view, which shows it alone on black) are compared
// apart from the rest.
// `scene`: the scene file both pictures show; empty, the demo.
Agreement agreementInAndOutOfTheMirror(const RgbImage& a, const RgbImage& b, const std::string& size,
                                       const TempDir& dir, int levels, const std::string& scene = {}) {
    const std::string maskPath = dir.file("mirror-mask.png");
    std::vector<std::string> args{"render", "--out", maskPath, "--size", size, "--view", "normals"};
    if (!scene.empty()) args.insert(args.end(), {"--scene", scene});
    const ProcessResult r = runDimple(args);
    EXPECT_EQ(r.status, 0) << r.err;
    const RgbImage mask = readRgbPng(maskPath);
    std::filesystem::remove(maskPath);
    int in = 0, inClose = 0, out = 0, outClose = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const bool close = glm::all(
                glm::lessThanEqual(glm::abs(glm::ivec3(a.at(x, y)) - glm::ivec3(b.at(x, y))), glm::ivec3(levels)));
            if (mask.at(x, y) != glm::u8vec3(0)) {
                ++in;
                inClose += close;
            } else {
                ++out;
                outClose += close;
            }
        }
    EXPECT_GT(in, 1000) << "the mirror covers too few pixels to judge";
    return {double(inClose) / std::max(in, 1), double(outClose) / std::max(out, 1)};
}

class Window : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb; }
    TempDir dir;
};

TEST_F(Window, ScreenshotShowsTheSameSceneAsTheHeadlessRender) {
    const std::string shot = dir.file("shot.png"), still = dir.file("still.png");
    const ProcessResult window = runInWindow({"--frames", "5", "--screenshot", shot, "--size", "640x360"}, dir.path());
    ASSERT_EQ(window.status, 0) << window.err;
    EXPECT_NE(window.out.find(shot), std::string::npos) << "prints the screenshot's path: " << window.out;
    const ProcessResult render = runDimple({"render", "--out", still, "--size", "640x360"});
    ASSERT_EQ(render.status, 0) << render.err;

    const RgbImage a = readRgbPng(shot), b = readRgbPng(still);
    ASSERT_EQ(a.width, 640);
    ASSERT_EQ(a.height, 360);
    ASSERT_EQ(b.width, 640);
    ASSERT_EQ(b.height, 360);
    // The back buffer read before the swap, not a black or undefined one.
    const glm::ivec3 sky(a.at(0, 0)), skyStill(b.at(0, 0));
    EXPECT_GT(sky.b, 100) << "top-left is not sky";
    // The sky does not move; 2 levels of rounding between the window's default
    // framebuffer and the offscreen target.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sky[c], skyStill[c], 2) << "channel " << c;
    // The ball (radius 52 pixels around the centre, where the camera looks)
    // mirrors the floor in its lower half: something other than the sky.
    const glm::ivec3 mirror(a.at(320, 215));
    EXPECT_GT(std::abs(mirror.b - sky.b) + std::abs(mirror.r - sky.r), 30) << "the mirror shows only sky";
    // The window advances real time (a few frames, well under a second), so the
    // orbiting objects have moved a little, and it draws a crosshair; the rest
    // of the picture, the mirror and what is around it each, must agree
    // within a few levels of lighting and rounding.
    const Agreement m = agreementInAndOutOfTheMirror(a, b, "640x360", dir, 8);
    EXPECT_GT(m.mirror, 0.9);
    EXPECT_GT(m.rest, 0.9);
}

// F12 saves what a recording would show: the scene, without the panel,
// the help or the note the last screenshot left on screen; Shift+F12 keeps
// them. The scene is still, so each F12 shot is the headless render's.
TEST_F(Window, F12ShowsTheSceneAloneAndShiftF12TheWindow) {
    const std::string scene = std::string(DIMPLE_SOURCE_DIR) + "/scenes/static.json", still = dir.file("still.png");
    const ProcessResult w = runInWindow({"--scene", scene, "--size", "320x180", "--frames", "9"}, dir.path(),
                                        "Tab@1,F1@2,F12@3,F12@5,Shift+F12@7");
    ASSERT_EQ(w.status, 0) << w.err;
    std::vector<std::string> shots;
    for (std::size_t at = 0, end; (end = w.out.find('\n', at)) != std::string::npos; at = end + 1)
        if (const std::string line = w.out.substr(at, end - at); line.ends_with(".png")) shots.push_back(line);
    ASSERT_EQ(shots.size(), 3u) << w.out;
    ASSERT_EQ(runDimple({"render", "--scene", scene, "--out", still, "--size", "320x180"}).status, 0);
    const RgbImage scene0 = readRgbPng(still);
    // Only rounding between the window's framebuffer and the offscreen target differs.
    EXPECT_GT(shareWithin(readRgbPng(dir.file(shots[0])), scene0, 2), 0.99) << "the first F12, with panel and help";
    EXPECT_GT(shareWithin(readRgbPng(dir.file(shots[1])), scene0, 2), 0.99) << "F12 with the first's note showing";
    // The panel and help cover a good part of a window this small.
    EXPECT_LT(shareWithin(readRgbPng(dir.file(shots[2])), scene0, 2), 0.9) << "Shift+F12 keeps them";
}

// The normals view is where craters are inspected: the window opens in it
// with --view normals, as render does, and shows what render shows.
TEST_F(Window, ViewNormalsOpensInTheNormalsView) {
    const std::string shot = dir.file("shot.png"), still = dir.file("still.png");
    const std::vector<std::string> view = {"--size", "320x180", "--view", "normals", "--crater", "0,0.3,1"};
    std::vector<std::string> window = {"--frames", "3", "--screenshot", shot};
    window.insert(window.end(), view.begin(), view.end());
    const ProcessResult w = runInWindow(window, dir.path());
    ASSERT_EQ(w.status, 0) << w.err;
    std::vector<std::string> render = {"render", "--out", still};
    render.insert(render.end(), view.begin(), view.end());
    ASSERT_EQ(runDimple(render).status, 0);
    const RgbImage a = readRgbPng(shot), b = readRgbPng(still);
    EXPECT_EQ(a.at(0, 0), glm::u8vec3(0, 0, 0)) << "everything but the ball is black";
    // Nothing moves in this view, so only rounding between the window's
    // framebuffer and the offscreen target, and the crosshair, differ.
    EXPECT_GT(shareWithin(a, b, 2), 0.99);
}

// Minimised (the framebuffer reads 0x0), defocused, shrunk to one pixel and
// grown again: none of it stops the window drawing the scene at its size.
TEST_F(Window, MinimiseFocusLossAndResizesLeaveTheSceneIntact) {
    // A still scene: 40 frames take a loaded machine seconds of real time,
    // and the demo's orbiting objects would move that far.
    const std::string scene = std::string(DIMPLE_SOURCE_DIR) + "/scenes/static.json";
    const std::string shot = dir.file("shot.png"), still = dir.file("still.png");
    const ProcessResult window =
        runInWindow({"--scene", scene, "--frames", "40", "--screenshot", shot, "--size", "320x200"}, dir.path(),
                    "minimise@3-8,unfocus@9,resize=1x1@12,resize=900x500@16,resize=640x360@22,minimise@24");
    ASSERT_EQ(window.status, 0) << window.err;
    EXPECT_EQ(window.err.find("error"), std::string::npos) << window.err;
    const ProcessResult render = runDimple({"render", "--scene", scene, "--out", still, "--size", "640x360"});
    ASSERT_EQ(render.status, 0) << render.err;
    const RgbImage a = readRgbPng(shot), b = readRgbPng(still);
    ASSERT_EQ(a.width, 640);
    ASSERT_EQ(a.height, 360);
    const Agreement m = agreementInAndOutOfTheMirror(a, b, "640x360", dir, 8, scene);
    EXPECT_GT(m.mirror, 0.9);
    EXPECT_GT(m.rest, 0.9);
}

// A person watching a pipe (`dimple | tee log`) sees F12's line when F12 is
// pressed: the script reads it while the window still runs, then ends it.
TEST_F(Window, AScreenshotsLineReachesAPipeWhileTheWindowRuns) {
    const ProcessResult r = runScriptOnXvfb(R"(
        mkfifo out
        "$DIMPLE" --size 160x100 --frames 1000000 > out &
        pid=$!
        exec 3< out
        if read -r -t 30 line <&3 && kill -0 $pid; then echo "read while running: $line"; fi
        kill $pid
        wait $pid
        true)",
                                            dir.path(), "F12@2");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.out.starts_with("read while running: dimple-")) << r.out;
    EXPECT_TRUE(r.out.ends_with(".png\n")) << r.out;
}

// DISPLAY names a server that is not there: one line that says so and
// points at what works without one.
TEST_F(Window, ADisplayThatCannotBeOpenedSuggestsRender) {
    const ProcessResult r =
        runProcess({"env", "DISPLAY=:99999", "XDG_CONFIG_HOME=" + dir.file("config"), DIMPLE_BIN, "--frames", "2"},
                   {dir.path(), kDisplayVariables});
    expectUsageError(r);
    EXPECT_NE(r.err.find(":99999"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("dimple render"), std::string::npos) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

TEST_F(Window, BadSceneExitsTwoWithoutAScreenshot) {
    const ProcessResult r = runInWindow(
        {"--frames", "2", "--screenshot", dir.file("shot.png"), "--scene", dir.file("absent.json")}, dir.path());
    expectUsageError(r);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

TEST_F(Window, ScreenshotIntoMissingDirectoryExitsTwoBeforeOpening) {
    const ProcessResult r = runInWindow({"--frames", "2", "--screenshot", dir.file("missing/shot.png")}, dir.path());
    expectUsageError(r);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

TEST_F(Window, SavingIntoAMissingDirectoryExitsTwoBeforeOpening) {
    const ProcessResult r =
        runInWindow({"--frames", "2", "--save-normal-map", dir.file("missing/map.png")}, dir.path(), "Space@1");
    expectUsageError(r);
    EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

TEST_F(Window, AShotAimedAtTheCameraIsRefusedAsRenderRefusesIt) {
    const TempDir elsewhere;
    const ProcessResult render =
        runDimple({"render", "--out", elsewhere.file("x.png"), "--size", "8x8", "--shoot-at", "0,1.6,6"});
    expectUsageError(render);
    const ProcessResult r = runInWindow(
        {"--frames", "2", "--screenshot", dir.file("shot.png"), "--shoot-at", "1,1,0", "--shoot-at", "0,1.6,6"},
        dir.path());
    expectUsageError(r);
    EXPECT_EQ(r.errLines(), render.errLines());
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

// Whether an 8192 cube can be made is the driver's to say; whatever it says,
// the window says the same as render, and before it draws anything.
TEST_F(Window, ACubeSizeTheGlCannotMakeIsRefusedAsRenderRefusesIt) {
    const TempDir elsewhere;
    const ProcessResult render =
        runDimple({"render", "--out", elsewhere.file("x.png"), "--size", "8x8", "--cube-size", "8192"});
    if (render.status == 0) GTEST_SKIP() << "this GL makes an 8192 cube";
    expectUsageError(render);
    const ProcessResult r =
        runInWindow({"--frames", "2", "--screenshot", dir.file("shot.png"), "--cube-size", "8192"}, dir.path());
    expectUsageError(r);
    EXPECT_EQ(r.errLines(), render.errLines());
    EXPECT_FALSE(std::filesystem::exists(dir.file("shot.png")));
}

} // namespace
} // namespace dimple::test
