// F9 in the window, on a virtual X server: the recording plays back with
// the length it reports, at the window's size, and holds the scene alone,
// not the panel and help drawn over it.

#include "cli/cli_fixture.h"
#include "support/decoded_video.h"
#include "support/temp_dir.h"

#include <regex>

namespace dimple::test {
namespace {

struct Recorded {
    std::string path;
    int frames = 0;
    double seconds = 0.0;
};

// The line the window prints as the recording stops.
Recorded recordedLine(const std::string& out) {
    static const std::regex kLine(R"(recorded (\S+\.mp4): (\d+) frames, ([0-9.]+) s, none dropped)");
    std::smatch m;
    if (!std::regex_search(out, m, kLine)) {
        ADD_FAILURE() << "no recording reported: " << out;
        return {};
    }
    return {m[1].str(), std::stoi(m[2].str()), std::stod(m[3].str())};
}

class WindowRecording : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb; }
    TempDir dir;
};

TEST_F(WindowRecording, F9WritesAClipThatPlaysForTheTimeRecorded) {
    // The panel (Tab) and the help (F1) are open throughout.
    const ProcessResult w = runInWindow({"--frames", "50", "--size", "320x180"}, dir.path(), "Tab@1,F1@2,F9@5,F9@45");
    ASSERT_EQ(w.status, 0) << w.err;
    EXPECT_EQ(w.err, "");
    const Recorded r = recordedLine(w.out);
    ASSERT_TRUE(r.path.starts_with("dimple-")) << r.path;
    auto video = decodeVideo(dir.file(r.path));
    ASSERT_TRUE(video) << video.error().message;
    EXPECT_EQ(video->codec, "h264");
    EXPECT_EQ(video->width, 320);
    EXPECT_EQ(video->height, 180);
    // 40 frames of a window capped at 100 fps take 0.4 s and more: 12 slots
    // of 1/30 s at least. Each frame the encoder took is in the clip, which
    // lasts until the last one's slot ends.
    EXPECT_GE(r.frames, 12);
    EXPECT_EQ(int(video->frames.size()), r.frames);
    EXPECT_NEAR(video->durationS, r.seconds, 0.5 / 30.0);
    EXPECT_GE(r.seconds * 30.0 + 0.5, r.frames);

    // The first frame is the scene as render draws it at time 0 (the window
    // was 50 ms or so into its clock): 32 dB measured, within H.264's loss
    // and that little motion. With the panel and help over it, as on the
    // screen, it measures 5.
    const std::string still = dir.file("still.png");
    ASSERT_EQ(runDimple({"render", "--out", still, "--size", "320x180"}).status, 0);
    EXPECT_GE(psnrDb(video->frames[0], readRgbPng(still)), 25.0);
}

// The clip's size is fixed at its start: a resize ends it, saying so, and
// what was recorded still plays.
TEST_F(WindowRecording, AResizeEndsTheRecordingAndKeepsWhatWasRecorded) {
    const ProcessResult w = runInWindow({"--frames", "30", "--size", "160x90"}, dir.path(), "F9@3,resize=200x100@20");
    ASSERT_EQ(w.status, 0) << w.err;
    EXPECT_NE(w.out.find("stopped as the window changed size"), std::string::npos) << w.out;
    const std::regex kLine(R"(recorded (\S+\.mp4): (\d+) frames)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(w.out, m, kLine)) << w.out;
    auto video = decodeVideo(dir.file(m[1].str()));
    ASSERT_TRUE(video) << video.error().message;
    EXPECT_EQ(int(video->frames.size()), std::stoi(m[2].str()));
    EXPECT_EQ(video->width, 160);
}

} // namespace
} // namespace dimple::test
