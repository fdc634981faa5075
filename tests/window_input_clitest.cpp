// The window driven as a person drives it, on a virtual X server: xdotool
// clicks and types into it while it runs, so what GLFW delivers is what a
// real mouse and keyboard would give, timing included.

#include "cli/cli_fixture.h"
#include "support/map_compare.h"
#include "support/temp_dir.h"

#include <filesystem>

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
    EXPECT_NE(r.out.find("unsaved edits kept in normal_map.autosave.png"), std::string::npos)
        << "no shot dented the ball: " << r.out;
    const Result<NormalMapImage> kept = loadNormalMap(dir.file("normal_map.autosave.png"), 16384);
    ASSERT_TRUE(kept) << kept.error().message;
    // A default crater (0.15 m on the 1 m ball) changes thousands of texels.
    EXPECT_GT(changedTexels(*kept, flatNormalMap(kept->width, kept->height)), 1000);
}

} // namespace
} // namespace dimple::test
