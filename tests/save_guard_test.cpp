// Which files a save may replace without asking, and the previous version
// kept when it replaces one: the bytes on disk, before and after.

#include "app/save_guard.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace dimple::test {
namespace {

using app::SaveGuard;

std::vector<std::uint8_t> bytes(const std::string& text) { return {text.begin(), text.end()}; }

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(SaveGuardNames, TheBackupAndTheSuggestionStayPngs) {
    EXPECT_EQ(app::backupPath("dir/normal_map.png"), "dir/normal_map.1.png");
    EXPECT_EQ(app::backupPath("map"), "map.1");
    TempDir dir;
    EXPECT_EQ(app::freeNameBeside(dir.file("map.png")), dir.file("map-2.png"));
    put(dir.file("map-2.png"), "taken");
    EXPECT_EQ(app::freeNameBeside(dir.file("map.png")), dir.file("map-3.png"));
}

TEST(SaveGuard, AFileNobodyLoadedOrWroteMustBeAskedAbout) {
    TempDir dir;
    const std::string path = dir.file("normal_map.png");
    SaveGuard guard;
    EXPECT_TRUE(guard.mayReplace(path)) << "nothing there to lose";
    put(path, "an earlier session's map");
    EXPECT_FALSE(guard.mayReplace(path));
    guard.loaded(dir.path() + "/./normal_map.png");
    EXPECT_TRUE(guard.mayReplace(path)) << "loaded by this session, under another spelling of its name";
}

TEST(SaveGuard, ReplacingKeepsThePreviousVersionOnce) {
    TempDir dir;
    const std::string path = dir.file("normal_map.png"), backup = dir.file("normal_map.1.png");
    SaveGuard guard;
    ASSERT_TRUE(guard.write(path, bytes("first")));
    EXPECT_FALSE(std::filesystem::exists(backup)) << "a new file replaces nothing";
    EXPECT_TRUE(guard.wrote(path));

    put(path, "another program's");
    SaveGuard next; // a later session, told to overwrite
    ASSERT_TRUE(next.write(path, bytes("second")));
    EXPECT_EQ(readFileBytes(backup), bytes("another program's"));
    EXPECT_EQ(readFileBytes(path), bytes("second"));
    ASSERT_TRUE(next.write(path, bytes("third")));
    EXPECT_EQ(readFileBytes(backup), bytes("another program's")) << "the file as it was before this session";
    EXPECT_EQ(readFileBytes(path), bytes("third"));
    EXPECT_EQ(dir.entries(), std::vector<std::string>({"normal_map.1.png", "normal_map.png"})) << "no temporary left";
}

TEST(SaveGuard, AFailureToKeepThePreviousVersionSavesNothing) {
    TempDir dir;
    const std::string path = dir.file("normal_map.png");
    put(path, "precious");
    // A directory where the backup would go: it cannot be written.
    std::filesystem::create_directory(dir.file("normal_map.1.png"));
    SaveGuard guard;
    const Status saved = guard.write(path, bytes("new"));
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().message.rfind(path + ": not saved, since its previous version cannot be kept as " +
                                              dir.file("normal_map.1.png") + ": ",
                                          0),
              0u)
        << saved.error().message;
    EXPECT_EQ(readFileBytes(path), bytes("precious"));
    EXPECT_FALSE(guard.wrote(path));
    EXPECT_FALSE(guard.mayReplace(path)) << "still not this session's to replace";
}

} // namespace
} // namespace dimple::test
