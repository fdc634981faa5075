// Denting the ball from the command line, as a person would: --crater
// presses where the direction leaves the ball, --save-normal-map keeps the
// result as a file that renders the same ball again, and bad directions or
// paths are one-line errors that write nothing.

#include "cli/cli_fixture.h"
#include "scene/normal_map_file.h"
#include "support/temp_dir.h"

#include <filesystem>

namespace dimple::test {
namespace {

class CraterCommand : public ::testing::Test {
protected:
    TempDir dir;
};

// How many bytes of two same-sized pictures differ by more than `slack`.
int differing(const RgbImage& a, const RgbImage& b, int slack) {
    int n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) n += std::abs(int(a.rgb[i]) - int(b.rgb[i])) > slack;
    return n;
}

const std::vector<std::string> kView = {"--size", "240x160", "--cube-size", "64", "--camera-position", "0,1.2,3"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

TEST_F(CraterCommand, DentsTheBallWhereTheDirectionLeavesIt) {
    const std::string plain = dir.file("plain.png"), dented = dir.file("dented.png"), map = dir.file("map.png");
    ASSERT_EQ(runDimple(with({"render", "--out", plain}, kView)).status, 0);
    const ProcessResult r =
        runDimple(with({"render", "--out", dented, "--crater", "0,0,1", "--crater", "0.5,0.5,1", "--crater-radius",
                        "0.3", "--crater-depth", "0.05", "--save-normal-map", map},
                       kView));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GT(differing(readRgbPng(plain), readRgbPng(dented), 8), 500);

    // The demo ball has radius 1, so 0.05 m deep is 0.05 ball radii; +Z
    // faces u = 0.5, v = 0.5, the middle of the map.
    const Result<NormalMapImage> saved = loadNormalMap(map, 16384);
    ASSERT_TRUE(saved) << saved.error().message;
    ASSERT_EQ(saved->width, 1024);
    ASSERT_EQ(saved->height, 512);
    // That texel's centre is half a texel (0.003 m) from the crater's in u
    // and in v; the profile, -depth (1 - 8 (d/r)^2) near its bottom, is
    // 1e-4 m short of the full depth there, and 16-bit steps add 1.5e-5.
    EXPECT_NEAR(saved->texels[std::size_t(256) * 1024 + 512].w, -0.05f, 3e-4f);
    // The back of the ball (-Z, the seam) is untouched: flat, to a 16-bit step.
    const glm::vec4 back = saved->texels[std::size_t(256) * 1024];
    EXPECT_NEAR(back.z, 1.0f, 1e-4f);
    EXPECT_NEAR(back.w, 0.0f, 1e-4f);
}

TEST_F(CraterCommand, SavedMapRendersTheSameBallAgain) {
    const std::string first = dir.file("first.png"), again = dir.file("again.png"), map = dir.file("map.png");
    for (const char* view : {"shaded", "normals"}) {
        ASSERT_EQ(runDimple(with({"render", "--out", first, "--view", view, "--crater", "0.2,0.1,1", "--crater-radius",
                                  "0.4", "--save-normal-map", map},
                                 kView))
                      .status,
                  0);
        const ProcessResult r = runDimple(with({"render", "--out", again, "--view", view, "--normal-map", map}, kView));
        ASSERT_EQ(r.status, 0) << r.err;
        // 16-bit file steps, then half floats: a level here and there, and
        // where a reflected edge crosses a pixel centre, that pixel flips.
        const RgbImage a = readRgbPng(first), b = readRgbPng(again);
        EXPECT_LE(differing(a, b, 1), int(a.rgb.size() / 1000)) << view;
    }
}

TEST_F(CraterCommand, WindowPressesTheSameCratersBeforeItsFirstFrame) {
    ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb;
    const std::string shot = dir.file("shot.png"), still = dir.file("still.png");
    const std::vector<std::string> crater = {"--crater", "0,0,1", "--crater-radius", "0.4", "--size", "320x200"};
    const ProcessResult window = runInWindow(with({"--frames", "2", "--screenshot", shot}, crater), dir.path());
    ASSERT_EQ(window.status, 0) << window.err;
    ASSERT_EQ(runDimple(with({"render", "--out", still}, crater)).status, 0);
    ASSERT_EQ(runDimple(with({"render", "--out", dir.file("plain.png"), "--size", "320x200"}, {})).status, 0);
    // The ball's middle, where the crater is: the window agrees with the
    // headless render (a few levels: real time moves the orbiting objects a
    // little) and not with the undented ball.
    const RgbImage a = readRgbPng(shot), b = readRgbPng(still), plain = readRgbPng(dir.file("plain.png"));
    const MiddleAgreement m = compareMiddle(a, b, &plain);
    EXPECT_GT(m.agree, m.compared * 9 / 10);
    EXPECT_LT(m.likePlain, m.compared / 4);
    // The same command line presses them again: they are the start, not
    // unsaved work, so quitting keeps no autosave of them.
    EXPECT_EQ(autosavesIn(dir.path()), std::vector<std::string>{});
    EXPECT_FALSE(std::filesystem::exists(dir.file("normal_map.autosave.png")));
}

// The render and the map it was rendered with are written together or not
// at all: here the picture's name is too long for the file system, which
// only the write itself finds out.
TEST_F(CraterCommand, AFailedRenderLeavesTheMapItWouldHaveSavedOverAsItWas) {
    const std::string map = dir.file("map.png");
    ASSERT_TRUE(saveNormalMap(map, flatNormalMap(64, 32)));
    const std::vector<std::uint8_t> before = readFileBytes(map);
    const ProcessResult r = runDimple({"render", "--out", dir.file(std::string(300, 'a') + ".png"), "--size", "16x16",
                                       "--normal-map", map, "--crater", "0,0,1", "--save-normal-map", map});
    expectUsageError(r);
    EXPECT_NE(r.err.find("cannot save"), std::string::npos) << r.err;
    EXPECT_EQ(readFileBytes(map), before);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"map.png"});
}

TEST_F(CraterCommand, ThePictureAndTheMapCannotBeOneFile) {
    const ProcessResult r = runDimple(
        {"render", "--out", dir.file("x.png"), "--crater", "0,0,1", "--save-normal-map", dir.path() + "/./x.png"});
    expectUsageError(r);
    EXPECT_NE(r.err.find("both name"), std::string::npos) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

struct BadCraterCase {
    const char* name;
    std::vector<std::string> args;
    const char* errorMentions;
};
void PrintTo(const BadCraterCase& c, std::ostream* os) { *os << c.name; }

class BadCrater : public CraterCommand, public ::testing::WithParamInterface<BadCraterCase> {};

TEST_P(BadCrater, IsOneLineAndWritesNothing) {
    std::vector<std::string> args = {"render", "--out", dir.file("out.png")};
    for (const std::string& a : GetParam().args) args.push_back(a == "{OUTDIR}" ? dir.path() : a);
    for (std::string& a : args)
        if (a.starts_with("{OUTDIR}")) a = dir.path() + a.substr(8);
    const ProcessResult r = runDimple(args);
    expectUsageError(r);
    if (!r.errLines().empty()) {
        EXPECT_NE(r.errLines()[0].find(GetParam().errorMentions), std::string::npos) << r.err;
    }
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadCrater,
    ::testing::Values(BadCraterCase{"ZeroDirection", {"--crater", "0,0,0"}, "--crater"},
                      BadCraterCase{"NotFinite", {"--crater", "1,inf,0"}, "inf"},
                      BadCraterCase{"TwoNumbers", {"--crater", "1,0"}, "1,0"},
                      BadCraterCase{
                          "NegativeRadius", {"--crater", "0,0,1", "--crater-radius", "-1"}, "--crater-radius"},
                      BadCraterCase{"ZeroDepth", {"--crater", "0,0,1", "--crater-depth", "0"}, "--crater-depth"},
                      BadCraterCase{"RadiusNotANumber", {"--crater", "0,0,1", "--crater-radius", "nan"}, "nan"},
                      // Finite as a double, infinite as the float it is kept in.
                      BadCraterCase{"RadiusPastFloat", {"--crater", "0,0,1", "--crater-radius", "1e39"}, "1e39"},
                      BadCraterCase{"SaveIntoMissingDirectory",
                                    {"--crater", "0,0,1", "--save-normal-map", "{OUTDIR}/missing/map.png"},
                                    "missing"},
                      BadCraterCase{"NormalMapMissing", {"--normal-map", "{OUTDIR}/absent.png"}, "absent.png"}),
    [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace dimple::test
