// When unsaved edits reach the disk, and that the autosave never touches a
// file that is not its own. The clock is the test's, so "two seconds of
// quiet" takes no time; the map is a small flat one.

#include "app/autosave.h"
#include "support/map_compare.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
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

TEST(AutosavePath, TheOldPlaceWasBesideTheMap) {
    EXPECT_EQ(app::legacyAutosavePath("dir/map.png"), "dir/map.autosave.png");
    EXPECT_EQ(app::legacyAutosavePath("map"), "map.autosave.png");
    EXPECT_EQ(app::legacyAutosavePath(".png"), ".png.autosave.png") << "a name that is only the extension keeps it";
}

TEST(AutosavePath, IsKeyedOnTheMapsOriginInTheStateFolder) {
    const auto at = [](const std::string& origin, const std::string& cwd) {
        return app::autosavePathFor("/state/dimple", origin, cwd, "normal_map.png");
    };
    const std::string map = at("maps/ball.png", "/home/u");
    EXPECT_TRUE(map.starts_with("/state/dimple/ball-")) << map;
    EXPECT_TRUE(map.ends_with(".autosave.png")) << map;
    EXPECT_EQ(at("/home/u/maps/ball.png", "/tmp"), map) << "the same file, named from elsewhere";
    EXPECT_EQ(at("./maps/../maps/ball.png", "/home/u"), map);
    EXPECT_NE(at("maps/ball.png", "/home/v"), map) << "another file of the same name";
    // The built-in map's dents belong to the folder they would be saved in.
    const std::string flat = at("", "/home/u");
    EXPECT_TRUE(flat.starts_with("/state/dimple/flat-")) << flat;
    EXPECT_NE(at("", "/home/v"), flat);
    EXPECT_NE(at("/home/u/normal_map.png", "/home/u"), flat) << "the flat map is not the file saved from it";
    EXPECT_EQ(app::autosavePathFor("", "maps/ball.png", "/home/u", "out/saved.png"), "out/saved.autosave.png")
        << "no state folder: beside the save path, as before";
}

TEST(AutosaveDirectory, IsTheXdgStateFolder) {
    const char* state = std::getenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    const std::string savedState = state ? state : "", savedHome = home ? home : "";
    setenv("XDG_STATE_HOME", "/xdg/state", 1);
    setenv("HOME", "/home/u", 1);
    EXPECT_EQ(app::autosaveDirectory(), "/xdg/state/dimple");
    setenv("XDG_STATE_HOME", "", 1);
    EXPECT_EQ(app::autosaveDirectory(), "/home/u/.local/state/dimple") << "an empty XDG_STATE_HOME is unset";
    unsetenv("XDG_STATE_HOME");
    unsetenv("HOME");
    EXPECT_EQ(app::autosaveDirectory(), "");
    state ? setenv("XDG_STATE_HOME", savedState.c_str(), 1) : unsetenv("XDG_STATE_HOME");
    home ? setenv("HOME", savedHome.c_str(), 1) : unsetenv("HOME");
}

TEST(AutosaveMigration, MovesAnOldAutosaveIntoTheStateFolderOnce) {
    TempDir dir;
    const std::string old = dir.file("normal_map.autosave.png"), moved = dir.file("state/dimple/flat-1.autosave.png");
    EXPECT_EQ(app::migrateAutosave(old, moved), std::nullopt) << "nothing there, nothing said";
    { std::ofstream(old) << "old bytes"; }
    const auto said = app::migrateAutosave(old, moved);
    ASSERT_TRUE(said);
    EXPECT_EQ(*said, "moved the autosave " + old + " to " + moved);
    EXPECT_FALSE(std::filesystem::exists(old));
    EXPECT_EQ(readFileBytes(moved), std::vector<std::uint8_t>({'o', 'l', 'd', ' ', 'b', 'y', 't', 'e', 's'}));
    // A second old one finds the place taken: both stay as they are.
    { std::ofstream(old) << "older"; }
    const auto taken = app::migrateAutosave(old, moved);
    ASSERT_TRUE(taken);
    EXPECT_NE(taken->find("left as it is"), std::string::npos) << *taken;
    EXPECT_EQ(std::filesystem::file_size(old), 5u);
    EXPECT_EQ(std::filesystem::file_size(moved), 9u);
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
    autosave.mapSaved(dir.file("saved.autosave.png"));
    EXPECT_FALSE(written());
    EXPECT_EQ(autosave.path(), dir.file("saved.autosave.png")) << "it follows the map to its new file";
    EXPECT_FALSE(autosave.blocked());
    // Saved again, to a file whose autosave slot another session holds.
    { std::ofstream(path) << "another session's"; }
    autosave.mapSaved(path);
    ASSERT_TRUE(autosave.blocked());
    EXPECT_FALSE(autosave.settle(2, true, download()));
    EXPECT_EQ(std::filesystem::file_size(path), 17u) << "not replaced";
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
    // A file where its folder would have to be made.
    { std::ofstream(dir.file("blocked")) << "a file"; }
    Autosave autosave(dir.file("blocked/map.autosave.png"));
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
