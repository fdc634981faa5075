// The window driven as a person drives it, on a virtual X server: xdotool
// clicks and types into it while it runs, so what GLFW delivers is what a
// real mouse and keyboard would give, timing included.

#include "cli/cli_fixture.h"
#include "support/map_compare.h"
#include "support/temp_dir.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace dimple::test {
namespace {

class WindowInput : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb;
        ASSERT_TRUE(onPath("xdotool")) << "xdotool is not installed: scripts/setup installs it (scripts/deps.txt)";
    }

    // Starts the window with `args`, waits until it shows and has the
    // keyboard, runs `actions` (shell, with the window's id in $id), and
    // waits for the window to quit. A window that never shows fails the
    // search after a minute rather than hang the test.
    ProcessResult drive(const std::string& args, const std::string& actions) {
        return runScriptOnXvfb("\"$DIMPLE\" " + args + R"( --frames 1000000 &
            pid=$!
            id=$(timeout 60 xdotool search --sync --onlyvisible --name '^dimple') || { kill $pid; exit 1; }
            xdotool windowfocus --sync "$id"
            )" + actions + R"(
            wait $pid)",
                               dir.path());
    }

    TempDir dir;
};

// `xdotool click` sends the press and the release together, so both land
// in one frame's events: the button is already up when the frame looks.
TEST_F(WindowInput, AClickQuickerThanAFrameShoots) {
    // The shot flies the 5 m to the ball in 0.25 s of the window's real time.
    const ProcessResult r = drive("--size 320x200", R"(xdotool mousemove --window "$id" 160 100 click 1
        sleep 1.5
        xdotool key Escape)");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("unsaved edits kept in "), std::string::npos) << "no shot dented the ball: " << r.out;
    const std::vector<std::string> autosaves = autosavesIn(dir.path());
    ASSERT_EQ(autosaves.size(), 1u) << r.out;
    const Result<NormalMapImage> kept = loadNormalMap(autosaves[0], 16384);
    ASSERT_TRUE(kept) << kept.error().message;
    // A default crater (0.15 m on the 1 m ball) changes thousands of texels.
    EXPECT_GT(changedTexels(*kept, flatNormalMap(kept->width, kept->height)), 1000);
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string word; in >> word;) out.push_back(word);
    return out;
}

// The share of pixels whose channels all lie within 8 levels of the other
// image's: lighting and rounding between the window's framebuffer and
// render's target stay within it. The orbiting objects, which the window
// moves in real time, and its crosshair are the few percent that do not.
double agreement(const RgbImage& a, const RgbImage& b) {
    int close = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            close +=
                glm::all(glm::lessThanEqual(glm::abs(glm::ivec3(a.at(x, y)) - glm::ivec3(b.at(x, y))), glm::ivec3(8)));
    return double(close) / double(a.width * a.height);
}

glm::vec3 numbersAfter(const std::vector<std::string>& flags, const std::string& name) {
    const auto at = std::find(flags.begin(), flags.end(), name);
    if (at == flags.end() || at + 1 == flags.end()) {
        ADD_FAILURE() << "no " << name;
        return glm::vec3(0.0f);
    }
    glm::vec3 v;
    EXPECT_EQ(std::sscanf((at + 1)->c_str(), "%f,%f,%f", &v.x, &v.y, &v.z), 3) << *(at + 1);
    return v;
}

// The window starts where the command line says, walks and turns, takes a
// screenshot (F12), prints its camera (P), goes Home and prints it again.
// render, given the printed flags, draws what the window showed. The
// prints wait a frame after F12: their note on screen is not in the shot.
TEST_F(WindowInput, ThePrintedCameraFlagsShowTheWindowsViewAndHomeGoesBackToTheStart) {
    const glm::vec3 position{0.5f, 1.4f, 5.0f}, target{0.0f, 1.1f, 0.0f};
    const std::string start = "--camera-position 0.5,1.4,5 --camera-target 0,1.1,0";
    const ProcessResult r = drive("--size 320x200 " + start, R"(sleep 0.3
        xdotool keydown w; sleep 0.4; xdotool keyup w
        xdotool mousemove_relative -- 60 -30
        sleep 0.3
        xdotool key F12
        sleep 0.3
        xdotool key p
        sleep 0.3
        xdotool key Home
        sleep 0.3
        xdotool key p
        sleep 0.3
        xdotool key Escape)");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<std::string> out = lines(r.out);
    ASSERT_EQ(out.size(), 3u) << r.out;
    const std::string &shot = out[0], &walked = out[1], &home = out[2];
    EXPECT_TRUE(walked.starts_with("--camera-position ")) << walked;
    EXPECT_NE(walked.find(" --camera-target "), std::string::npos) << walked;
    // Home puts the camera where it started; the target is rebuilt from a
    // yaw and pitch, so it may differ in the last bits of a float.
    EXPECT_EQ(numbersAfter(words(home), "--camera-position"), position) << home;
    EXPECT_LT(glm::distance(numbersAfter(words(home), "--camera-target"), target), 1e-5f) << home;

    const auto renderWith = [&](const std::string& flags) {
        std::vector<std::string> args = {"render", "--out", dir.file("still.png"), "--size", "320x200"};
        for (const std::string& w : words(flags)) args.push_back(w);
        const ProcessResult rendered = runDimple(args);
        EXPECT_EQ(rendered.status, 0) << rendered.err;
        return readRgbPng(dir.file("still.png"));
    };
    const RgbImage window = readRgbPng(dir.file(shot));
    ASSERT_EQ(window.width, 320);
    EXPECT_GT(agreement(window, renderWith(walked)), 0.95);
    // The walk matters: from the start the same frame is another picture,
    // so agreeing with the walked view is not agreeing with any view.
    EXPECT_LT(agreement(window, renderWith(start)), 0.8);
}

} // namespace
} // namespace dimple::test
