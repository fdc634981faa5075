// What a person typing `dimple ...` sees: a usage error or bad input is one
// line and status 2 and writes nothing; a render writes a PNG of the size
// asked for; with no display the bare command renders the demo to a file.

#include "cli/cli_fixture.h"
#include "core/pass_timer.h"
#include "support/temp_dir.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <regex>

namespace dimple::test {
namespace {

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Placeholders in a case's arguments: {OUT} is a file in an empty output
// directory, {OUTDIR} that directory, {SCENE} a scene file holding the case's
// text, {IN} the directory of inputs.
struct BadInputCase {
    const char* name;
    std::vector<std::string> args;
    const char* errorMentions; // the error line must contain this, so it says what was wrong
    const char* sceneText = "{}";
};

const BadInputCase kBadInputCases[] = {
    {"UnknownFlag", {"render", "--out", "{OUT}", "--no-such-flag"}, "--no-such-flag"},
    {"UnknownFlagWindow", {"--no-such-flag", "--screenshot", "{OUT}"}, "--no-such-flag"},
    {"UnknownCommand", {"rendr", "--out", "{OUT}"}, "rendr"},
    {"SizeZero", {"render", "--out", "{OUT}", "--size", "0x5"}, "0x5"},
    {"SizeOneNumber", {"render", "--out", "{OUT}", "--size", "12"}, "12"},
    {"SizeLetters", {"render", "--out", "{OUT}", "--size", "axb"}, "axb"},
    {"SizeHuge", {"render", "--out", "{OUT}", "--size", "99999x10"}, "99999x10"},
    {"SizeWindow", {"--size", "axb", "--screenshot", "{OUT}"}, "axb"},
    {"CameraPositionTwoNumbers", {"render", "--out", "{OUT}", "--camera-position", "1,2"}, "1,2"},
    {"CameraTargetNotFinite", {"render", "--out", "{OUT}", "--camera-target", "0,nan,0"}, "nan"},
    {"CameraTargetIsPosition",
     {"render", "--out", "{OUT}", "--camera-position", "0,1,0", "--camera-target", "0,1,0"},
     "camera"},
    {"ReflectionsUnknown", {"render", "--out", "{OUT}", "--reflections", "foo"}, "foo"},
    {"ReflectionsUnknownWindow", {"--reflections", "foo", "--screenshot", "{OUT}"}, "foo"},
    {"FpsCapNegative", {"--fps-cap", "-1", "--screenshot", "{OUT}"}, "--fps-cap"},
    {"FramesZero", {"--frames", "0", "--screenshot", "{OUT}"}, "--frames"},
    {"ShootAtTheCameraWindow", {"--shoot-at", "0,1.6,6", "--screenshot", "{OUT}"}, "camera's position"},
    {"BenchFramesZero", {"bench", "--frames", "0"}, "--frames"},
    {"CubeSizeTooSmall", {"render", "--out", "{OUT}", "--cube-size", "3"}, "--cube-size"},
    {"TimeNegative", {"render", "--out", "{OUT}", "--time", "-1"}, "--time"},
    {"TimeNotANumber", {"render", "--out", "{OUT}", "--time", "nan"}, "nan"},
    {"BenchCraterRadiusNotANumber", {"bench", "--craters", "1", "--crater-radius", "nan"}, "nan"},
    {"OutMissing", {"render"}, "--out"},
    {"OutIntoMissingDirectory", {"render", "--out", "{OUTDIR}/missing/x.png"}, "missing"},
    {"ScreenshotIntoMissingDirectory", {"--screenshot", "{OUTDIR}/missing/x.png"}, "missing"},
    // A picture's name says its format: .png, .jpg or .jpeg (any case), or - for stdout.
    {"OutBmp", {"render", "--out", "{OUTDIR}/x.bmp"}, ".jpg"},
    {"OutNoExtension", {"render", "--out", "{OUTDIR}/x"}, "--out"},
    {"ScreenshotBmp", {"--screenshot", "{OUTDIR}/x.bmp"}, "--screenshot"},
    {"ScreenshotToStandardOutput", {"--screenshot", "-"}, "--screenshot"},
    {"QualityForAPng", {"render", "--out", "{OUT}", "--quality", "50"}, "--quality"},
    {"QualityWithoutAScreenshot", {"--quality", "50"}, "--quality"},
    {"QualityZero", {"render", "--out", "{OUTDIR}/x.jpg", "--quality", "0"}, "--quality"},
    {"QualityPastAHundred", {"render", "--out", "{OUTDIR}/x.jpg", "--quality", "101"}, "--quality"},
    // A lossy normal map would bend the edits.
    {"SaveNormalMapAsJpeg", {"render", "--out", "{OUT}", "--save-normal-map", "{OUTDIR}/m.jpg"}, "--save-normal-map"},
    {"SaveNormalMapAsJpegWindow",
     {"--save-normal-map", "{OUTDIR}/m.jpg", "--screenshot", "{OUT}"},
     "--save-normal-map"},
    {"SceneMissing", {"render", "--out", "{OUT}", "--scene", "{IN}/absent.json"}, "absent.json"},
    {"SceneSyntaxError", {"render", "--out", "{OUT}", "--scene", "{SCENE}"}, "scene.json:1:", "{\"sky\": }"},
    {"SceneUnknownKey", {"render", "--out", "{OUT}", "--scene", "{SCENE}"}, "unknown key", "{\"bal\": {}}"},
    {"SceneBadValue",
     {"render", "--out", "{OUT}", "--scene", "{SCENE}"},
     "ball.radius",
     "{\"ball\": {\"radius\": -1}}"},
    {"SceneMissingWindow", {"--scene", "{IN}/absent.json", "--screenshot", "{OUT}"}, "absent.json"},
    {"NormalMapMissing", {"render", "--out", "{OUT}", "--normal-map", "{IN}/absent.png"}, "absent.png"},
    // An empty path would otherwise read as the option left out.
    {"OutEmpty", {"render", "--out", ""}, "--out"},
    {"SceneEmpty", {"render", "--out", "{OUT}", "--scene", ""}, "--scene"},
    {"NormalMapEmpty", {"render", "--out", "{OUT}", "--normal-map", ""}, "--normal-map"},
    {"SaveNormalMapEmpty", {"render", "--out", "{OUT}", "--save-normal-map", ""}, "--save-normal-map"},
    {"ScreenshotEmpty", {"--screenshot", ""}, "--screenshot"},
    {"OutIsADirectory", {"render", "--out", "{OUTDIR}"}, "not a file"},
    {"FpsCapNotWhole", {"--fps-cap", "1.5", "--screenshot", "{OUT}"}, "whole number"},
    {"FpsCapTooHigh", {"--fps-cap", "10001", "--screenshot", "{OUT}"}, "--fps-cap"},
    {"ViewUnknown", {"render", "--out", "{OUT}", "--view", "foo"}, "foo"},
    {"ViewUnknownWindow", {"--view", "foo", "--screenshot", "{OUT}"}, "foo"},
    {"CubeSizeLetters", {"render", "--out", "{OUT}", "--cube-size", "abc"}, "abc"},
    {"CubeSizePastTheLargest", {"render", "--out", "{OUT}", "--cube-size", "16385"}, "--cube-size"},
    {"BenchCaptureUnknown", {"bench", "--capture", "foo"}, "foo"},
    // Removed, and said so: run as faces, a comparison of the two would
    // quietly measure one method twice.
    {"BenchCaptureLayeredRemoved", {"bench", "--capture", "layered"}, "the layered capture was removed"},
    {"BenchOrbitNotANumber", {"bench", "--orbit", "nan"}, "nan"},
    {"SamplesNotOffered", {"render", "--out", "{OUT}", "--samples", "3"}, "--samples: 3 is not 1, 2, 4, 8 or 16"},
    {"SamplesZero", {"render", "--out", "{OUT}", "--samples", "0"}, "--samples: 0 is not 1, 2, 4, 8 or 16"},
    {"SamplesNotANumber", {"render", "--out", "{OUT}", "--samples", "4x"}, "4x"},
    {"BenchSamplesTooMany", {"bench", "--samples", "32"}, "--samples: 32 is not"},
    {"BenchNormalMapTooNarrow", {"bench", "--normal-map-size", "3"}, "--normal-map-size"},
    {"BenchNormalMapAndItsSize", {"bench", "--normal-map", "{IN}/m.png", "--normal-map-size", "64"}, "excludes"},
    {"BenchCratersWithoutTheBall", {"bench", "--no-ball", "--craters", "2"}, "no ball"},
    {"FramesPastAnInt", {"--frames", "99999999999", "--screenshot", "{OUT}"}, "out of range"},
    {"BenchSceneMissing", {"bench", "--scene", "{IN}/absent.json"}, "absent.json"},
    // An option of another command says whose it is; a misspelt one, what it is near.
    {"OptionOfOtherCommands",
     {"render", "--orbit", "30", "--out", "{OUT}"},
     "--orbit is an option of bench, not render"},
    // render --frames (render_clip_clitest.cpp): a clip or sequence it cannot write is refused before a frame is drawn.
    {"ClipUnknownExtension", {"render", "--frames", "3", "--out", "{OUTDIR}/clip.avi"}, "clip.avi"},
    {"SequenceWithoutItsNumber", {"render", "--frames", "3", "--out", "{OUTDIR}/frame.png"}, "need a %d"},
    {"SequenceWithTwoNumbers", {"render", "--frames", "3", "--out", "{OUTDIR}/f-%d-%d.png"}, "has two"},
    {"SequenceWithAStringConversion", {"render", "--frames", "3", "--out", "{OUTDIR}/f-%s.png"}, "'%s'"},
    {"FpsZero", {"render", "--frames", "3", "--fps", "0", "--out", "{OUTDIR}/clip.mp4"}, "--fps"},
    {"FpsWithoutFrames", {"render", "--fps", "10", "--out", "{OUT}"}, "--frames"},
    {"ClipWithoutFrames", {"render", "--out", "{OUTDIR}/clip.mp4"}, "needs --frames"},
    {"CodecTheContainerCannotHold",
     {"render", "--frames", "3", "--video-codec", "libx264", "--out", "{OUTDIR}/clip.webm"},
     "a .webm cannot hold libx264"},
    {"CodecInAGif", {"render", "--frames", "3", "--video-codec", "libx264", "--out", "{OUTDIR}/clip.gif"}, "GIF"},
    {"CodecUnknown", {"render", "--frames", "3", "--video-codec", "libnope", "--out", "{OUTDIR}/clip.mp4"}, "libnope"},
    {"CodecForASequence",
     {"render", "--frames", "3", "--video-codec", "libx264", "--out", "{OUTDIR}/f-%d.png"},
     "clip"},
    {"CrfPastTheCodecsRange", {"render", "--frames", "3", "--crf", "52", "--out", "{OUTDIR}/clip.mp4"}, "libx264"},
    {"CrfForAGif", {"render", "--frames", "3", "--crf", "20", "--out", "{OUTDIR}/clip.gif"}, "--crf"},
    {"GifFasterThanItPlays", {"render", "--frames", "3", "--fps", "60", "--out", "{OUTDIR}/clip.gif"}, "50 fps"},
    {"OddSizeInAnMp4", {"render", "--frames", "3", "--size", "161x90", "--out", "{OUTDIR}/clip.mp4"}, "even"},
    {"ClipFolderMissing", {"render", "--frames", "3", "--out", "{OUTDIR}/absent/clip.mp4"}, "does not exist"},
    {"SequenceFolderMissing", {"render", "--frames", "3", "--out", "{OUTDIR}/absent/f-%04d.png"}, "does not exist"},
    {"QualityForAClip", {"render", "--frames", "3", "--quality", "80", "--out", "{OUTDIR}/clip.mp4"}, "--crf"},
    {"OptionOfRenderInTheWindow", {"--out", "{OUT}"}, "--out is an option of render, not the window"},
    {"WindowOptionBeforeRender",
     {"--screenshot", "{OUT}", "render", "--out", "{OUT}"},
     "--screenshot is an option of the window, not render"},
    {"MisspeltOption", {"--framez", "3", "--screenshot", "{OUT}"}, "(did you mean --frames?)"},
    {"MisspeltCommand", {"rendr", "--out", "{OUT}"}, "(did you mean render?)"},
    {"SceneMisspeltKey",
     {"render", "--out", "{OUT}", "--scene", "{SCENE}"},
     R"(ball: unknown key "raduis" (did you mean "radius"?))",
     R"({"ball": {"raduis": 2}})"},
    {"SceneDuplicateKey",
     {"render", "--out", "{OUT}", "--scene", "{SCENE}"},
     R"(scene.json:3:5: ball: duplicate key "radius")",
     "{\"ball\": {\n    \"radius\": 1,\n    \"radius\": 2}}"},
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

std::string expand(std::string arg, const TempDir& in, const TempDir& out) {
    const std::pair<const char*, std::string> names[] = {{"{OUTDIR}", out.path()},
                                                         {"{OUT}", out.file("out.png")},
                                                         {"{SCENE}", in.file("scene.json")},
                                                         {"{IN}", in.path()}};
    for (const auto& [name, value] : names)
        if (const auto at = arg.find(name); at != std::string::npos)
            arg.replace(at, std::string_view(name).size(), value);
    return arg;
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, FailsWithOneLineAndStatusTwoWritingNothing) {
    const BadInputCase& c = GetParam();
    const TempDir in, out;
    writeText(in.file("scene.json"), c.sceneText);
    std::vector<std::string> args;
    for (const std::string& a : c.args) args.push_back(expand(a, in, out));

    // Run inside the output directory too, so a stray default-named file would show.
    const ProcessResult r = runDimple(args, out.path());
    expectUsageError(r);
    EXPECT_NE(r.err.find(c.errorMentions), std::string::npos) << r.err;
    EXPECT_EQ(out.entries(), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInput, ::testing::ValuesIn(kBadInputCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, SyntaxErrorPointsAtTheLineAndColumn) {
    const TempDir dir;
    // The stray "0.3" is on line 2, columns 29 to 31.
    writeText(dir.file("scene.json"), "{\n  \"sky\": { \"top\": [0.1, 0.2 0.3] }\n}\n");
    const ProcessResult r = runDimple({"render", "--out", dir.file("out.png"), "--scene", dir.file("scene.json")});
    expectUsageError(r);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.err, m, std::regex("scene\\.json:(\\d+):(\\d+): "))) << r.err;
    EXPECT_EQ(m[1], "2");
    // Anywhere on the offending token is where a person would look.
    EXPECT_GE(std::stoi(m[2]), 29) << r.err;
    EXPECT_LE(std::stoi(m[2]), 31) << r.err;
}

TEST(Cli, FailedRenderLeavesTheExistingFileAsItWas) {
    const TempDir dir;
    const std::string path = dir.file("out.png");
    writeText(path, "the picture from yesterday");
    const std::vector<std::uint8_t> before = readFileBytes(path);
    writeText(dir.file("broken.json"), "{\"sky\": ");
    const std::vector<std::vector<std::string>> failing = {
        {"render", "--out", path, "--scene", dir.file("broken.json")},
        {"render", "--out", path, "--size", "axb"},
        {"render", "--out", path, "--normal-map", dir.file("absent.png")},
    };
    for (const auto& args : failing) {
        SCOPED_TRACE(args.back());
        expectUsageError(runDimple(args, dir.path()));
        EXPECT_EQ(readFileBytes(path), before);
        EXPECT_EQ(dir.entries(), (std::vector<std::string>{"broken.json", "out.png"}));
    }
}

// The README's promise: a still is anti-aliased unless asked otherwise, at
// four samples, and one sample is the unsmoothed frame.
TEST(Cli, RenderSupersamplesFourTimesByDefault) {
    const TempDir dir;
    const auto rendered = [&](const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {"render", "--out", dir.file(name), "--size", "160x90"};
        args.insert(args.end(), extra.begin(), extra.end());
        EXPECT_EQ(runDimple(args).status, 0);
        return readFileBytes(dir.file(name));
    };
    const auto byDefault = rendered("default.png", {});
    EXPECT_EQ(byDefault, rendered("four.png", {"--samples", "4"}));
    EXPECT_NE(byDefault, rendered("one.png", {"--samples", "1"}));
}

TEST(Cli, HelpExitsZero) {
    // Each help names the command's own options: the window's, render's --out, bench's --no-ball.
    const std::pair<std::vector<std::string>, const char*> helps[] = {
        {{"--help"}, "--fps-cap"}, {{"render", "--help"}, "--out"}, {{"bench", "--help"}, "--no-ball"}};
    for (const auto& [args, mentions] : helps) {
        SCOPED_TRACE(args.front());
        const ProcessResult r = runDimple(args);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        EXPECT_NE(r.out.find("--size"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find(mentions), std::string::npos) << r.out;
    }
}

// The help says what each option does when left out (command_line_test
// checks each against the parser); here, that the program prints it.
TEST(Cli, HelpShowsDefaults) {
    const ProcessResult r = runDimple({"bench", "--help"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("(default: 120)"), std::string::npos) << r.out;
}

// "dimple VERSION (git describe)": the project's version, and where the
// source is a git checkout, the commit it was built from.
TEST(Cli, VersionNamesTheProjectVersionAndTheCommit) {
    const ProcessResult r = runDimple({"--version"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, std::regex(R"(dimple ([^ ]+)(?: \((.+)\))?\n)"))) << r.out;
    EXPECT_EQ(m[1], DIMPLE_PROJECT_VERSION);
    const ProcessResult head = runProcess({"git", "-C", DIMPLE_SOURCE_DIR, "rev-parse", "HEAD"});
    if (head.status != 0) GTEST_SKIP() << "the source is not a git checkout here: " << head.err;
    // `git describe` names a commit: a tag, "TAG-N-gHASH" or a bare hash, and
    // "-dirty" for a tree with changes. It is HEAD or, committed to since the
    // build, one of HEAD's ancestors.
    std::string described = m[2].str();
    if (described.ends_with("-dirty")) described.resize(described.size() - 6);
    std::smatch hash;
    if (std::regex_search(described, hash, std::regex(R"(-g([0-9a-f]+)$)"))) described = hash[1];
    const ProcessResult ancestor =
        runProcess({"git", "-C", DIMPLE_SOURCE_DIR, "merge-base", "--is-ancestor", described, "HEAD"});
    EXPECT_EQ(ancestor.status, 0) << r.out << ancestor.err;
}

// A tree without git (a release tarball) still builds, with the version alone.
TEST(Cli, VersionWithoutGitIsTheProjectVersionAlone) {
    const TempDir dir;
    for (const char* git : {"git", ""}) {
        SCOPED_TRACE(git);
        const std::string out = dir.file("version.cpp");
        const ProcessResult r = runProcess({DIMPLE_CMAKE, "-DSOURCE_DIR=" + dir.path(), "-DVERSION=9.8",
                                            std::string("-DGIT_EXECUTABLE=") + git, "-DOUT=" + out, "-P",
                                            DIMPLE_SOURCE_DIR "/cmake/version.cmake"});
        ASSERT_EQ(r.status, 0) << r.err;
        std::ifstream in(out);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_NE(text.find(R"(return "9.8";)"), std::string::npos) << text;
    }
}

struct SizeCase {
    const char* name;
    std::vector<std::string> sizeArgs;
    int width, height;
};

void PrintTo(const SizeCase& c, std::ostream* os) { *os << c.name; }

class RenderSize : public ::testing::TestWithParam<SizeCase> {};

TEST_P(RenderSize, WritesAPngOfTheRequestedSize) {
    const SizeCase& c = GetParam();
    const TempDir dir;
    std::vector<std::string> args = {"render", "--out", dir.file("x.png")};
    args.insert(args.end(), c.sizeArgs.begin(), c.sizeArgs.end());
    const ProcessResult r = runDimple(args, dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
    const RgbImage image = readRgbPng(dir.file("x.png"));
    EXPECT_EQ(image.width, c.width);
    EXPECT_EQ(image.height, c.height);
    // Saved atomically: no temporary file left beside it.
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"x.png"});
}

INSTANTIATE_TEST_SUITE_P(Cli, RenderSize,
                         ::testing::Values(SizeCase{"Default", {}, 1280, 720},
                                           // Odd widths catch row padding in the read-back.
                                           SizeCase{"OddWidth", {"--size", "97x31"}, 97, 31},
                                           SizeCase{"OnePixel", {"--size", "1x1"}, 1, 1}),
                         [](const auto& info) { return std::string(info.param.name); });

class StraightDown : public ::testing::TestWithParam<const char*> {};

TEST_P(StraightDown, CameraSeesTheBallFromAbove) {
    const TempDir dir;
    const ProcessResult r = runDimple({"render", "--out", dir.file("down.png"), "--size", "64x64", "--camera-position",
                                       "0,8,0", "--camera-target", "0,1,0", "--reflections", GetParam()});
    ASSERT_EQ(r.status, 0) << r.err;
    const RgbImage image = readRgbPng(dir.file("down.png"));
    ASSERT_EQ(image.width, 64);
    // The top of the ball mirrors the sky straight above it: the demo's sky top
    // (0.35, 0.55, 0.9). A degenerate up vector would give NaNs, black or
    // garbage. 6 levels: the gradient changes a little across the pixel's cone.
    const glm::u8vec3 centre = image.at(32, 32);
    const glm::ivec3 skyTop(89, 140, 230);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(int(centre[c]), skyTop[c], 6) << "channel " << c;
    // Below the ball in the picture lies the checkered floor, grey under a
    // white light (its two colours differ by at most 0.03 between channels).
    const glm::u8vec3 floor = image.at(32, 60);
    EXPECT_LT(std::max({floor.r, floor.g, floor.b}) - std::min({floor.r, floor.g, floor.b}), 16)
        << +floor.r << "," << +floor.g << "," << +floor.b;
}

INSTANTIATE_TEST_SUITE_P(Cli, StraightDown, ::testing::Values("centre", "center", "corrected"),
                         [](const auto& info) { return std::string(info.param); });

TEST(Cli, NoDisplayRendersTheDemoToAFileAndSaysWhere) {
    const TempDir dir;
    const ProcessResult r = runDimple({"--size", "64x48"}, dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("dimple-demo.png"), std::string::npos) << r.out;
    ASSERT_EQ(dir.entries(), std::vector<std::string>{"dimple-demo.png"});
    const RgbImage image = readRgbPng(dir.file("dimple-demo.png"));
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 48);
}

// Every duration in the report, wherever it is nested: the keys with "_ms".
void forEachDuration(const nlohmann::json& j, const std::string& path, bool inDuration,
                     const std::function<void(const std::string&, const nlohmann::json&)>& f) {
    if (j.is_object()) {
        for (const auto& [key, value] : j.items())
            forEachDuration(value, path + "." + key, inDuration || key.find("_ms") != std::string::npos, f);
    } else if (inDuration) {
        f(path, j);
    }
}

TEST(Cli, BenchPrintsOneJsonObject) {
    const ProcessResult r = runDimple({"bench", "--frames", "3", "--size", "32x32"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json out = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(out.is_object()) << r.out;
    EXPECT_EQ(out.value("frames", 0), 3);
    for (const char* key : {"frame_ms_median", "frame_ms_p95"}) {
        ASSERT_TRUE(out.contains(key) && out[key].is_number()) << key;
        EXPECT_GT(out[key].get<double>(), 0.0) << key;
    }
    const std::string renderer = out.value("gl_renderer", std::string{});
    EXPECT_FALSE(renderer.empty());
    // The clock the passes were timed with, and the figures that chose it,
    // kept apart from the run's own so that they are not read for them.
    const std::string timer = out.value("pass_timer", std::string{});
    EXPECT_TRUE(timer == "glfinish" || timer == "timer_query") << timer;
    EXPECT_FALSE(out.contains("pass_timer_check"));
    ASSERT_TRUE(out.contains("diagnostics") && out["diagnostics"].contains("pass_timer_check")) << r.out;
    EXPECT_GT(out["diagnostics"]["pass_timer_check"]["fenced_ms"].value("main", 0.0), 0.0);
}

// The demo's main view draws the triangles of what it sees: some, and
// fewer with the camera turned away from everything. Loading takes time.
TEST(Cli, BenchCountsTheMainViewsTrianglesAndTheLoad) {
    const auto bench = [](std::vector<std::string> extra) {
        std::vector<std::string> args = {"bench", "--frames", "2", "--size", "32x32", "--no-ball"};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult r = runDimple(args);
        EXPECT_EQ(r.status, 0) << r.err;
        return nlohmann::json::parse(r.out, nullptr, false);
    };
    const nlohmann::json ahead = bench({});
    const nlohmann::json up = bench({"--camera-target", "0,100,6"});
    ASSERT_TRUE(ahead.is_object() && up.is_object());
    EXPECT_GT(ahead.value("triangles_per_frame", 0.0), 0.0) << ahead;
    EXPECT_LT(up.value("triangles_per_frame", -1.0), ahead.value("triangles_per_frame", 0.0)) << up;
    ASSERT_TRUE(ahead.contains("load_ms") && ahead["load_ms"].is_number()) << ahead;
    EXPECT_GE(ahead["load_ms"].get<double>(), 0.0);
}

// What the run was asked to do, so that it can be run again from its report.
TEST(Cli, BenchRecordsItsInputs) {
    const ProcessResult demo = runDimple({"bench", "--frames", "1", "--size", "32x16"});
    ASSERT_EQ(demo.status, 0) << demo.err;
    const nlohmann::json d = nlohmann::json::parse(demo.out, nullptr, false);
    ASSERT_TRUE(d.is_object()) << demo.out;
    EXPECT_TRUE(d.contains("scene") && d["scene"].is_null()) << demo.out; // the built-in demo
    EXPECT_EQ(d.value("size", std::string{}), "32x16");
    EXPECT_EQ(d.value("orbit", -1.0), 0.0);
    EXPECT_EQ(d.value("capture", std::string{}), "auto");
    // The map the run used, with or without craters: the built-in one here.
    EXPECT_TRUE(std::regex_match(d.value("normal_map_size", std::string{}), std::regex(R"(\d+x\d+)"))) << demo.out;

    const TempDir dir;
    writeText(dir.file("scene.json"), R"({"objects": [{"type": "box", "orbit": {}}]})");
    const ProcessResult r = runDimple({"bench", "--frames", "1", "--size", "32x16", "--scene", dir.file("scene.json"),
                                       "--orbit", "0.1", "--capture", "faces", "--normal-map-size", "64"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json out = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(out.is_object()) << r.out;
    EXPECT_EQ(out.value("scene", std::string{}), dir.file("scene.json"));
    EXPECT_EQ(out.value("orbit", 0.0), 0.1); // as written, not the float's 0.10000000149
    EXPECT_EQ(out.value("capture", std::string{}), "faces");
    EXPECT_EQ(out.value("capture_method", std::string{}), "faces");
    EXPECT_EQ(out.value("normal_map_size", std::string{}), "64x32");
}

// Durations to the microsecond; counts whole; means of per-frame counts
// (capture_faces_per_frame and the like) may be fractional.
TEST(Cli, BenchRoundsDurationsAndCountsWhole) {
    const ProcessResult r = runDimple({"bench", "--frames", "3", "--size", "32x32", "--craters", "3"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json out = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(out.is_object()) << r.out;
    int durations = 0;
    forEachDuration(out, "", false, [&](const std::string& path, const nlohmann::json& v) {
        ASSERT_TRUE(v.is_number()) << path;
        const double us = v.get<double>() * 1000.0;
        // A double holds the rounded figure to far better than this.
        EXPECT_NEAR(us, std::round(us), 1e-6) << path << " = " << v.dump();
        ++durations;
    });
    EXPECT_GE(durations, 15); // the headline figures, crater_ms and the diagnostics
    for (const char* key : {"frames", "objects", "craters", "crater_texels", "cube_size", "mirror_reused_frames"})
        EXPECT_TRUE(out.contains(key) && out[key].is_number_integer())
            << key << " = " << out.value(key, nlohmann::json()).dump();
}

// The bench takes its timer queries only where they agree with fences pass
// by pass (core/pass_timer.h, tested with figures of its own): what it
// printed follows from the figures it printed beside it.
TEST(Cli, BenchTimesWithQueriesOnlyWhereTheyAgreeWithFences) {
    const ProcessResult r = runDimple({"bench", "--frames", "2", "--size", "640x360"});
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json out = nlohmann::json::parse(r.out, nullptr, false);
    ASSERT_TRUE(out.is_object()) << r.out;
    const nlohmann::json& check = out["diagnostics"]["pass_timer_check"];
    std::vector<double> fenced, queried;
    for (const char* pass : {"capture", "main", "mirror", "present"}) {
        fenced.push_back(check["fenced_ms"][pass].get<double>());
        queried.push_back(check["queried_ms"][pass].get<double>());
    }
    EXPECT_EQ(out.value("pass_timer", std::string{}),
              timerQueriesBelievable(queried, fenced) ? "timer_query" : "glfinish")
        << check.dump();
}

// --craters: each frame's share of craters is timed and measured in texels,
// on the map --normal-map-size asks for.
TEST(Cli, BenchCratersReportTheirCostAndTheirTexels) {
    const auto bench = [](const std::string& width, const std::string& radius) {
        const ProcessResult r = runDimple({"bench", "--frames", "4", "--size", "64x64", "--craters", "4",
                                           "--normal-map-size", width, "--crater-radius", radius});
        EXPECT_EQ(r.status, 0) << r.err;
        return nlohmann::json::parse(r.out, nullptr, false);
    };
    const nlohmann::json small = bench("512", "0.15");
    ASSERT_TRUE(small.is_object());
    EXPECT_EQ(small.value("craters", 0), 4);
    EXPECT_EQ(small.value("normal_map_size", std::string{}), "512x256");
    EXPECT_GT(small.value("crater_ms", 0.0), 0.0);
    const double texels = small.value("crater_texels", 0.0);
    EXPECT_GT(texels, 0.0);
    // The same crater in metres on a map 8 times as wide covers 64 times the
    // texels; the rectangles around its pieces and their one-texel rims make
    // that less, never near 8.
    EXPECT_GT(bench("4096", "0.15").value("crater_texels", 0.0), 16.0 * texels);
    // An eighth of the radius there is the same footprint again, give or
    // take those rims.
    const double same = bench("4096", "0.01875").value("crater_texels", 0.0);
    EXPECT_GT(same, texels / 4.0);
    EXPECT_LT(same, texels * 4.0);
}

} // namespace
} // namespace dimple::test
