// `render --frames`: a clip plays back as asked (read with FFmpeg's own
// demuxer and decoder), its frames are the stills `render --time` gives for
// their times, and an interrupted or failed run leaves what it says it
// leaves. The bad inputs are BadInput cases in cli_clitest.cpp. Frames are
// 160x90 and few, so that the suite stays quick.

#include "cli/cli_fixture.h"
#include "support/decoded_video.h"
#include "support/temp_dir.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace dimple::test {
namespace {

const std::vector<std::string> kSmall = {"--size", "160x90"};
constexpr int kWidth = 160, kHeight = 90;

std::vector<std::string> renderArgs(const std::string& out, std::vector<std::string> more) {
    std::vector<std::string> args = {"render", "--out", out};
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// The still `render --time` draws: the reference each frame must equal.
RgbImage still(const TempDir& dir, double timeS, std::vector<std::string> more = {}) {
    const std::string path = dir.file(fmt::format("still-{}.png", timeS));
    more.insert(more.end(), {"--time", fmt::format("{}", timeS)});
    const ProcessResult r = runDimple(renderArgs(path, more));
    EXPECT_EQ(r.status, 0) << r.err;
    return readRgbPng(path);
}

DecodedVideo decoded(const std::string& path) {
    auto video = decodeVideo(path);
    EXPECT_TRUE(video) << video.error().message;
    return video ? *video : DecodedVideo{};
}

// H.264 at its default CRF (23) on 160x90 of the demo: frames come back at
// 31 to 32 dB, held down by 4:2:0 colour, which halves the chroma's
// resolution at every coloured edge of so small a frame; x264's choices
// vary a little with its thread count, hence the 3 dB to spare. A wrong
// colour matrix or range costs more than that, and a frame of the wrong
// time (the last frame against the first's still) measures 27.
constexpr double kMp4PsnrDb = 28.0;

TEST(RenderClip, AThreeSecondMp4PlaysWithTheFramesSizeAndRateAsked) {
    const TempDir dir;
    const ProcessResult r = runDimple(renderArgs(dir.file("clip.mp4"), {"--frames", "90", "--fps", "30"}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, ""); // no progress line off a terminal
    const DecodedVideo video = decoded(dir.file("clip.mp4"));
    EXPECT_EQ(video.codec, "h264");
    EXPECT_EQ(video.width, kWidth);
    EXPECT_EQ(video.height, kHeight);
    EXPECT_DOUBLE_EQ(video.fps, 30.0);
    EXPECT_EQ(video.frames.size(), 90u);
    EXPECT_NEAR(video.durationS, 3.0, 0.5 / 30.0);
}

TEST(RenderClip, Mp4FramesEqualTheStillsOfTheirTimesWithinTheCodecsLoss) {
    const TempDir dir;
    const ProcessResult r = runDimple(renderArgs(dir.file("clip.mp4"), {"--frames", "30", "--fps", "10"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const DecodedVideo video = decoded(dir.file("clip.mp4"));
    ASSERT_EQ(video.frames.size(), 30u);
    for (const int k : {0, 15, 29}) {
        SCOPED_TRACE(k);
        EXPECT_GE(psnrDb(video.frames[std::size_t(k)], still(dir, k / 10.0)), kMp4PsnrDb);
    }
}

// Exactly: a sequence's PNGs are lossless, and the clip's one context, warm
// capture and change tracking must draw what a fresh process draws. The
// shot, its crater and the camera's turn all move with the frames.
TEST(RenderClip, SequenceFramesAreExactlyTheStillsOfTheirTimes) {
    const TempDir dir;
    const std::vector<std::string> moving = {"--shoot-at", "0,1.2,0", "--camera-orbit", "20"};
    std::vector<std::string> args = moving;
    args.insert(args.end(), {"--frames", "6", "--fps", "8"});
    const ProcessResult r = runDimple(renderArgs(dir.file("frame-%04d.png"), args));
    ASSERT_EQ(r.status, 0) << r.err;
    for (const int k : {0, 3, 5}) {
        SCOPED_TRACE(k);
        const RgbImage frame = readRgbPng(dir.file(fmt::format("frame-{:04d}.png", k)));
        EXPECT_EQ(differingBytes(frame, still(dir, k / 8.0, moving)), 0u);
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("frame-0006.png")));
    EXPECT_GT(differingBytes(readRgbPng(dir.file("frame-0000.png")), readRgbPng(dir.file("frame-0005.png"))), 0u);
}

// The turntable: the camera turns about its target's vertical by the rate
// times the frame's time, so a full turn is back where it started and half
// a turn looks at the scene from the other side.
TEST(RenderClip, CameraOrbitTurnsTheCameraAboutItsTarget) {
    const TempDir dir;
    const RgbImage start = still(dir, 1.0);
    const auto turned = [&](const char* degPerS) { return still(dir, 1.0, {"--camera-orbit", degPerS}); };
    // A float rotation by 360 degrees is not exactly none: a pixel or two at
    // an edge falls the other way (68 dB measured). Half a turn measures 16.
    EXPECT_GE(psnrDb(turned("360"), start), 40.0);
    EXPECT_LT(psnrDb(turned("180"), start), 25.0);
}

TEST(RenderClip, AGifHasTheFramesAndSizeAskedAndThePicturesColours) {
    const TempDir dir;
    const ProcessResult r = runDimple(renderArgs(dir.file("clip.gif"), {"--frames", "12", "--fps", "12"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const DecodedVideo video = decoded(dir.file("clip.gif"));
    EXPECT_EQ(video.codec, "gif");
    EXPECT_EQ(video.width, kWidth);
    EXPECT_EQ(video.height, kHeight);
    ASSERT_EQ(video.frames.size(), 12u);
    // 256 colours made from the frames: the demo's flat colours come back
    // nearly exact, its shaded ones within a few levels (51 dB measured). A
    // palette wrong by 8 levels everywhere would be 30 dB.
    EXPECT_GE(psnrDb(video.frames[0], still(dir, 0.0)), 40.0);
}

TEST(RenderClip, AWebmIsVp9) {
    const TempDir dir;
    const ProcessResult r = runDimple(renderArgs(dir.file("clip.webm"), {"--frames", "8", "--fps", "24"}));
    ASSERT_EQ(r.status, 0) << r.err;
    const DecodedVideo video = decoded(dir.file("clip.webm"));
    EXPECT_EQ(video.codec, "vp9");
    EXPECT_EQ(video.frames.size(), 8u);
    EXPECT_DOUBLE_EQ(video.fps, 24.0);
}

// Sends SIGINT once the clip has its first frame (the file is created with
// it), as Ctrl+C in a terminal would; the run has frames enough that it is
// far from done then.
ProcessResult interrupted(const TempDir& dir, const std::string& out, const std::string& firstFile) {
    const std::string script = fmt::format(
        R"("$0" render --size 160x90 --frames 100000 --out '{}' & pid=$!
for i in $(seq 600); do [ -e '{}' ] && break; sleep 0.1; done
sleep 0.5; kill -INT $pid; wait $pid)",
        out, firstFile);
    return runProcess({"bash", "-c", script, DIMPLE_BIN}, {dir.path(), kDisplayVariables});
}

TEST(RenderClip, CtrlCFinishesTheClipWithTheFramesDone) {
    const TempDir dir;
    const ProcessResult r = interrupted(dir, "clip.mp4", "clip.mp4");
    EXPECT_EQ(r.status, 130) << r.err;
    ASSERT_EQ(r.errLines().size(), 1u) << r.err;
    int done = 0;
    ASSERT_EQ(std::sscanf(r.err.c_str(), "dimple: interrupted after %d of 100000 frames", &done), 1) << r.err;
    EXPECT_NE(r.err.find(fmt::format("clip.mp4 holds {} frame", done)), std::string::npos) << r.err;
    const DecodedVideo video = decoded(dir.file("clip.mp4"));
    EXPECT_GE(done, 1);
    EXPECT_EQ(int(video.frames.size()), done);
}

TEST(RenderClip, CtrlCKeepsASequencesCompleteFrames) {
    const TempDir dir;
    const ProcessResult r = interrupted(dir, "f-%d.png", "f-0.png");
    EXPECT_EQ(r.status, 130) << r.err;
    int done = 0;
    ASSERT_EQ(std::sscanf(r.err.c_str(), "dimple: interrupted after %d of 100000 frames", &done), 1) << r.err;
    // Every frame it counts is whole, and nothing else was left: no half-written temporary file.
    std::vector<std::string> expected;
    for (int k = 0; k < done; ++k) expected.push_back(fmt::format("f-{}.png", k));
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(dir.entries(), expected);
    EXPECT_EQ(readRgbPng(dir.file(fmt::format("f-{}.png", done - 1))).width, kWidth);
}

// The limit stands in for a full disk: the write fails part-way (EFBIG,
// where a full disk gives ENOSPC, through the same path).
TEST(RenderClip, AWriteFailingMidClipNamesTheFileAndRemovesIt) {
    const TempDir dir;
    const std::string out = dir.file("clip.mp4");
    ProcessResult r;
    {
        const FileSizeLimit limit(16 * 1024);
        r = runDimple(renderArgs(out, {"--frames", "300", "--fps", "30"}));
    }
    expectUsageError(r);
    EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the partial file was removed"), std::string::npos) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

// A person at a terminal sees how far it has got; a log gets nothing (the
// other tests' stderr is empty). `script` gives the run a terminal.
TEST(RenderClip, ATerminalShowsProgressUnlessQuiet) {
    if (!onPath("script")) GTEST_SKIP() << "script (util-linux) is not installed";
    const TempDir dir;
    const auto onTerminal = [&](const std::string& more) {
        const std::string command = fmt::format("'{}' render --size 160x90 --frames 5 --out '{}' {} 2>&1", DIMPLE_BIN,
                                                dir.file("f-%d.png"), more);
        return runProcess({"script", "-qec", command, "/dev/null"}, {dir.path(), kDisplayVariables});
    };
    const ProcessResult shown = onTerminal("");
    EXPECT_EQ(shown.status, 0) << shown.out;
    EXPECT_NE(shown.out.find("frame 5 of 5"), std::string::npos) << shown.out;
    EXPECT_NE(shown.out.find("left"), std::string::npos) << shown.out;
    const ProcessResult quiet = onTerminal("--quiet");
    EXPECT_EQ(quiet.status, 0) << quiet.out;
    EXPECT_EQ(quiet.out.find("frame"), std::string::npos) << quiet.out;
}

} // namespace
} // namespace dimple::test
