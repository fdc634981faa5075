// When unsaved edits reach the disk, and that the autosave never touches a
// file that is not its own. The clock is the test's, so "two seconds of
// quiet" takes no time; the map is a small flat one.

#include "app/autosave.h"
#include "support/map_compare.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace dimple::test {
namespace {

using app::Autosave;
using namespace std::chrono_literals;

class AutosaveTest : public ::testing::Test {
protected:
    // Flat but for one texel, so that what is written can be told apart.
    static NormalMapImage edited() {
        NormalMapImage map = flatNormalMap(8, 4);
        map.texels[3].w = 0.25f;
        return map;
    }
    Autosave::Download download() {
        return [this] {
            ++downloads;
            return edited();
        };
    }
    // The file is there and holds the edits, to 16-bit rounding.
    bool written() const {
        if (!std::filesystem::exists(path)) return false;
        const Result<NormalMapImage> kept = loadNormalMap(path, 64);
        return kept && kept->width == 8 && largestTexelDifference(*kept, edited()) < 1e-3f;
    }

    TempDir dir;
    const std::string path = dir.file("map.autosave.png");
    const app::AutosaveClock::time_point t0{};
    int downloads = 0;
};

TEST(AutosavePath, SitsBesideTheMap) {
    EXPECT_EQ(app::autosavePath("dir/map.png"), "dir/map.autosave.png");
    EXPECT_EQ(app::autosavePath("map"), "map.autosave.png");
    EXPECT_EQ(app::autosavePath(".png"), ".png.autosave.png") << "a name that is only the extension keeps it";
}

TEST_F(AutosaveTest, WritesAfterAQuietSpell) {
    {
        Autosave autosave(path);
        autosave.tick(t0, 1, true, download());
        autosave.tick(t0 + Autosave::kQuiet - 1ms, 1, true, download());
        EXPECT_EQ(downloads, 0) << "still within the quiet spell";
        autosave.tick(t0 + Autosave::kQuiet, 1, true, download());
        EXPECT_EQ(downloads, 1);
    } // the destructor waits for the write
    EXPECT_TRUE(written());
}

TEST_F(AutosaveTest, WritesWithinTheMaxDelayWhileChangesKeepComing) {
    {
        Autosave autosave(path);
        std::uint64_t state = 1;
        auto now = t0;
        // A change every second never leaves two seconds of quiet.
        for (; now < t0 + Autosave::kMaxDelay; now += 1s) {
            autosave.tick(now, state++, true, download());
            EXPECT_EQ(downloads, 0) << "at " << (now - t0) / 1s << " s";
        }
        autosave.tick(now, state++, true, download());
        EXPECT_EQ(downloads, 1);
    }
    EXPECT_TRUE(written());
}

TEST_F(AutosaveTest, NothingUnsavedNothingWritten) {
    Autosave autosave(path);
    autosave.tick(t0, 1, false, download());
    autosave.tick(t0 + 1h, 1, false, download());
    const auto settled = autosave.settle(1, false, download());
    ASSERT_TRUE(settled);
    EXPECT_FALSE(*settled);
    EXPECT_EQ(downloads, 0);
    EXPECT_FALSE(written());
}

TEST_F(AutosaveTest, SettleWritesOnlyWhatTheFileLacks) {
    Autosave autosave(path);
    auto settled = autosave.settle(3, true, download());
    ASSERT_TRUE(settled);
    EXPECT_TRUE(*settled);
    EXPECT_TRUE(written());
    settled = autosave.settle(3, true, download());
    ASSERT_TRUE(settled);
    EXPECT_FALSE(*settled) << "the file holds state 3 already";
    EXPECT_EQ(downloads, 1);
    // Undone back to what the map's file holds: still kept, since the
    // person may want it back; only a save lets it go.
    settled = autosave.settle(0, false, download());
    ASSERT_TRUE(settled);
    EXPECT_TRUE(written());
}

TEST_F(AutosaveTest, SavingTheMapDeletesItsAutosave) {
    Autosave autosave(path);
    ASSERT_TRUE(autosave.settle(1, true, download()));
    ASSERT_TRUE(written());
    autosave.mapSaved(dir.file("map.png"));
    EXPECT_FALSE(written());
    EXPECT_EQ(autosave.path(), path);
}

TEST_F(AutosaveTest, AForeignFileIsNeverTouched) {
    { std::ofstream(path) << "not a PNG, and not ours"; }
    const auto size = std::filesystem::file_size(path);
    Autosave autosave(path);
    autosave.block("it is not a PNG");
    autosave.tick(t0, 1, true, download());
    autosave.tick(t0 + 1h, 1, true, download());
    const auto settled = autosave.settle(1, true, download());
    ASSERT_FALSE(settled) << "unsaved edits it cannot keep are reported";
    EXPECT_NE(settled.error().message.find("not a PNG"), std::string::npos) << settled.error().message;
    EXPECT_TRUE(autosave.settle(0, false, download())) << "nothing unsaved: nothing to keep";
    EXPECT_EQ(std::filesystem::file_size(path), size) << "neither written over nor deleted";
    EXPECT_EQ(downloads, 0);
}

TEST_F(AutosaveTest, AFailedWriteIsRetriedLaterNotEveryFrame) {
    Autosave autosave(dir.file("missing/map.autosave.png"));
    autosave.tick(t0, 1, true, download());
    const auto due = t0 + Autosave::kQuiet;
    autosave.tick(due, 1, true, download());
    ASSERT_EQ(downloads, 1);
    // Waits for the write that fails, and fails itself.
    EXPECT_FALSE(autosave.settle(1, true, download()));
    ASSERT_EQ(downloads, 2);
    autosave.tick(due + 1s, 1, true, download());
    autosave.tick(due + Autosave::kMaxDelay, 1, true, download());
    EXPECT_EQ(downloads, 2) << "not every frame";
    autosave.tick(due + 1s + Autosave::kMaxDelay, 1, true, download());
    EXPECT_EQ(downloads, 3) << "but again after the delay";
}

} // namespace
} // namespace dimple::test
