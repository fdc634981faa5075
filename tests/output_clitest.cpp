// What `dimple` writes, as a person names it: a .jpg is a JPEG of the
// picture, `--out -` is the PNG on standard output, and a photo given as a
// normal map is rendered with one warning that says so. (Names it refuses
// are BadInput cases in cli_clitest.cpp.)

#include "cli/cli_fixture.h"
#include "scene/jpeg_image.h"
#include "support/painted_images.h"
#include "support/temp_dir.h"

#include <filesystem>
#include <fstream>

namespace dimple::test {
namespace {

const std::vector<std::string> kSmall = {"--size", "160x120"};

std::vector<std::string> renderTo(const std::string& out, std::vector<std::string> more = {}) {
    std::vector<std::string> args = {"render", "--out", out};
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

Image16 decodedJpeg(const std::string& path) {
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    EXPECT_GE(bytes.size(), 2u);
    if (bytes.size() >= 2) {
        EXPECT_EQ(bytes[0], 0xFF) << "not a JPEG's start-of-image marker";
        EXPECT_EQ(bytes[1], 0xD8) << "not a JPEG's start-of-image marker";
    }
    Result<Image16> image = decodeJpeg(bytes, path);
    EXPECT_TRUE(image) << image.error().message;
    return image ? *image : Image16{};
}

TEST(Output, AJpgNameWritesAJpegOfThePicture) {
    const TempDir dir;
    ASSERT_EQ(runDimple(renderTo(dir.file("x.png"))).status, 0);
    const RgbImage png = readRgbPng(dir.file("x.png"));
    // Any case of either extension.
    for (const char* name : {"x.jpg", "x.JPEG"}) {
        SCOPED_TRACE(name);
        const ProcessResult r = runDimple(renderTo(dir.file(name)));
        ASSERT_EQ(r.status, 0) << r.err;
        const Image16 jpeg = decodedJpeg(dir.file(name));
        ASSERT_EQ(jpeg.width, png.width);
        ASSERT_EQ(jpeg.height, png.height);
        double sum = 0.0;
        for (std::size_t i = 0; i < png.rgb.size(); ++i) sum += std::abs(int(jpeg.pixels[i] / 257) - int(png.rgb[i]));
        // The default quality (90) costs about a level on average in a
        // render; 2 is still loss no one sees, and far under what a wrong
        // picture (a black frame, swapped channels) would give.
        EXPECT_LT(sum / double(png.rgb.size()), 2.0);
    }
}

TEST(Output, QualityTradesTheFileSizeForLoss) {
    const TempDir dir;
    std::uintmax_t lastSize = 0;
    for (const char* quality : {"20", "60", "95"}) {
        SCOPED_TRACE(quality);
        const std::string path = dir.file(std::string("q") + quality + ".jpg");
        const ProcessResult r = runDimple(renderTo(path, {"--quality", quality}));
        ASSERT_EQ(r.status, 0) << r.err;
        const std::uintmax_t size = std::filesystem::file_size(path);
        EXPECT_GT(size, lastSize);
        lastSize = size;
    }
}

std::vector<std::uint8_t> bytesOf(const std::string& text) { return {text.begin(), text.end()}; }

TEST(Output, DashSendsThePngDownAPipeAndNothingElse) {
    const TempDir dir, cwd;
    ASSERT_EQ(runDimple(renderTo(dir.file("x.png"))).status, 0);
    // Through a real pipe, as `dimple render --out - | viewer` would.
    std::vector<std::string> shell = {"sh", "-c", "\"$0\" \"$@\" | cat", DIMPLE_BIN};
    for (const std::string& arg : renderTo("-")) shell.push_back(arg);
    const ProcessResult r = runProcess(shell, {cwd.path(), kDisplayVariables});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(bytesOf(r.out) == readFileBytes(dir.file("x.png")))
        << "standard output holds " << r.out.size() << " bytes, not the PNG's";
    EXPECT_EQ(cwd.entries(), std::vector<std::string>{}) << "no file named -";
}

TEST(Output, DashWithASavedMapWritesTheMapAndThenThePicture) {
    const TempDir dir;
    const std::vector<std::string> dent = {"--crater", "0,0,1", "--save-normal-map"};
    std::vector<std::string> toFile = dent, toPipe = dent;
    toFile.push_back(dir.file("file-map.png"));
    toPipe.push_back(dir.file("pipe-map.png"));
    ASSERT_EQ(runDimple(renderTo(dir.file("x.png"), toFile)).status, 0);
    const ProcessResult r = runDimple(renderTo("-", toPipe));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(bytesOf(r.out) == readFileBytes(dir.file("x.png")));
    EXPECT_EQ(readFileBytes(dir.file("pipe-map.png")), readFileBytes(dir.file("file-map.png")));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"file-map.png", "pipe-map.png", "x.png"}))
        << "the map written atomically: no temporary file left";
}

// The names pass their checks; the run fails later, when the scene loads.
TEST(Output, DashAfterAFailureSendsNothingAndSavesNoMap) {
    const TempDir dir;
    const ProcessResult r = runDimple(renderTo(
        "-", {"--normal-map", dir.file("absent.png"), "--crater", "0,0,1", "--save-normal-map", dir.file("map.png")}));
    expectUsageError(r);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{});
}

class PhotoAsNormalMap : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(writePngAtomic(photo, photoLikeImage(640, 480), 8)); }
    TempDir dir;
    const std::string photo = dir.file("holiday.png");
};

// One line on stderr naming the file; the render goes ahead.
void expectOneWarning(const ProcessResult& r, const std::string& path) {
    const std::vector<std::string> lines = r.errLines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_TRUE(lines[0].starts_with("dimple: warning: " + path + ": ")) << lines[0];
}

TEST_F(PhotoAsNormalMap, RendersWithOneWarning) {
    const ProcessResult r = runDimple(renderTo(dir.file("x.png"), {"--normal-map", photo}));
    ASSERT_EQ(r.status, 0) << r.err;
    expectOneWarning(r, photo);
    EXPECT_EQ(readRgbPng(dir.file("x.png")).width, 160);
}

TEST_F(PhotoAsNormalMap, NamedByTheSceneWarnsTheSame) {
    std::ofstream(dir.file("scene.json")) << R"({"ball": {"normal_map": ")" << photo << R"("}})";
    const ProcessResult r = runDimple(renderTo(dir.file("x.png"), {"--scene", dir.file("scene.json")}));
    ASSERT_EQ(r.status, 0) << r.err;
    expectOneWarning(r, photo);
}

TEST(Output, ADentedSavedMapAndAPaintedOneRenderWithoutAWarning) {
    const TempDir dir;
    const std::string dented = dir.file("dented.png"), painted = dir.file("painted.png");
    ASSERT_EQ(runDimple(renderTo(dir.file("x.png"),
                                 {"--crater", "0,0,1", "--crater", "0.6,0.3,0.74", "--crater", "0,1,0",
                                  "--crater-radius", "0.4", "--crater-depth", "0.1", "--save-normal-map", dented}))
                  .status,
              0);
    ASSERT_TRUE(writePngAtomic(painted, paintedNormalMap(1024, 512), 8));
    for (const std::string& map : {dented, painted}) {
        SCOPED_TRACE(map);
        const ProcessResult r = runDimple(renderTo(dir.file("x.png"), {"--normal-map", map}));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
    }
}

// The panel's note sits at the bottom middle of the window, and a warning
// is drawn in its error colour (1, 0.45, 0.4): reddish pixels there that
// the same view without the warning lacks.
int reddishPixelsAtTheBottom(const RgbImage& image) {
    int count = 0;
    for (int y = image.height - 40; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::ivec3 c(image.at(x, y));
            count += c.r > 150 && c.r - c.g > 60 && c.r - c.b > 60;
        }
    return count;
}

TEST_F(PhotoAsNormalMap, TheWindowSaysSoOnScreenToo) {
    ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb;
    const std::string shot = dir.file("shot.png");
    const std::vector<std::string> args = {"--size", "640x360", "--frames", "6", "--screenshot", shot};
    const ProcessResult plain = runInWindow(args, dir.path());
    ASSERT_EQ(plain.status, 0) << plain.err;
    const int before = reddishPixelsAtTheBottom(readRgbPng(shot));

    std::vector<std::string> withPhoto = args;
    withPhoto.insert(withPhoto.end(), {"--normal-map", photo});
    const ProcessResult started = runInWindow(withPhoto, dir.path());
    ASSERT_EQ(started.status, 0) << started.err;
    expectOneWarning(started, photo);
    EXPECT_GT(reddishPixelsAtTheBottom(readRgbPng(shot)), before + 50) << "no warning on screen";

    // Dropped on the window: the same warning, after the line that it loaded.
    const ProcessResult dropped = runInWindow(args, dir.path(), "drop=" + photo + "@2");
    ASSERT_EQ(dropped.status, 0) << dropped.err;
    expectOneWarning(dropped, photo);
    EXPECT_NE(dropped.out.find("loaded the normal map " + photo), std::string::npos) << dropped.out;
    EXPECT_GT(reddishPixelsAtTheBottom(readRgbPng(shot)), before + 50) << "no warning on screen";
}

} // namespace
} // namespace dimple::test
