// The settings file as a person opens it in an editor: the crater size
// reads as the decimal that was meant, and reads back as the same float.

#include "app/settings.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

namespace dimple::app {
namespace {

std::string writtenText(const test::TempDir& dir, CraterSize size) {
    StoredSettings s;
    s.craterSize = size;
    const std::string path = dir.file("dimple/settings.json");
    const Status written = writeSettings(path, s);
    EXPECT_TRUE(written) << written.error().message;
    const std::vector<std::uint8_t> bytes = test::readFileBytes(path);
    return {bytes.begin(), bytes.end()};
}

struct Written {
    float value;
    const char* text;
};

class SettingsFloat : public testing::TestWithParam<Written> {};

TEST_P(SettingsFloat, IsWrittenAsItsShortestDecimal) {
    const test::TempDir dir;
    const Written w = GetParam();
    const std::string text = writtenText(dir, {w.value, w.value});
    EXPECT_NE(text.find(std::string("\"crater_radius\": ") + w.text + ",\n"), std::string::npos) << text;
    EXPECT_NE(text.find(std::string("\"crater_depth\": ") + w.text + ",\n"), std::string::npos) << text;
}

INSTANTIATE_TEST_SUITE_P(Values, SettingsFloat,
                         testing::Values(Written{0.04f, "0.04"}, Written{0.15f, "0.15"}, Written{0.3f, "0.3"},
                                         Written{0.1875f, "0.1875"}, Written{0.001f, "0.001"}, Written{0.05f, "0.05"}));

// What +/- make: powers of 1.25 on the default sizes, none of them short.
TEST(Settings, EveryCraterSizeReadsBackAsTheSameFloat) {
    const test::TempDir dir;
    for (int step = -12; step <= 12; ++step) {
        const float scale = std::pow(1.25f, float(step));
        const CraterSize size{0.15f * scale, 0.04f * scale};
        writtenText(dir, size);
        const Result<StoredSettings> read = readSettings(dir.file("dimple/settings.json"));
        ASSERT_TRUE(read) << read.error().message;
        EXPECT_EQ(read->craterSize.radiusM, size.radiusM) << "step " << step;
        EXPECT_EQ(read->craterSize.depthM, size.depthM) << "step " << step;
    }
}

TEST(Settings, TheAntiAliasingReadsBack) {
    const test::TempDir dir;
    const std::string path = dir.file("dimple/settings.json");
    StoredSettings s;
    s.samples = 16;
    ASSERT_TRUE(writeSettings(path, s));
    const Result<StoredSettings> read = readSettings(path);
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_EQ(read->samples, 16);
}

// A count the panel cannot offer is a file someone edited by hand: said so,
// naming it, and the window starts on the defaults.
TEST(Settings, ASampleCountThePanelLacksIsAnError) {
    const test::TempDir dir;
    const std::string path = dir.file("settings.json");
    std::ofstream(path) << R"({"samples": 3})";
    const Result<StoredSettings> read = readSettings(path);
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().message.find(path), std::string::npos) << read.error().message;
    EXPECT_NE(read.error().message.find("samples"), std::string::npos) << read.error().message;
}

} // namespace
} // namespace dimple::app
