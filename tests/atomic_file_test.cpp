// writeFileAtomic: the new bytes arrive whole, or the old file stays as it
// was; either way no temporary file is left beside it.

#include "core/atomic_file.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

namespace dimple {
namespace {

using test::FileSizeLimit;
using test::readFileBytes;
using test::TempDir;

const std::vector<std::uint8_t> kOld = {'o', 'l', 'd', '\n'};

std::vector<std::uint8_t> manyBytes(std::size_t n) {
    std::vector<std::uint8_t> bytes(n);
    for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(i * 7);
    return bytes;
}

mode_t permissions(const std::string& path) {
    struct stat st {};
    ::stat(path.c_str(), &st);
    return st.st_mode & 07777;
}

TEST(AtomicFile, WritesANewFile) {
    TempDir dir;
    const auto bytes = manyBytes(100000);
    ASSERT_TRUE(writeFileAtomic(dir.file("a.bin"), bytes).ok());
    EXPECT_EQ(readFileBytes(dir.file("a.bin")), bytes);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.bin"});
}

TEST(AtomicFile, WritesAnEmptyFile) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomic(dir.file("empty"), {}).ok());
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("empty")));
    EXPECT_EQ(std::filesystem::file_size(dir.file("empty")), 0u);
}

TEST(AtomicFile, ReplacesAnExistingFile) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomic(dir.file("a"), kOld).ok());
    const auto bytes = manyBytes(10);
    ASSERT_TRUE(writeFileAtomic(dir.file("a"), bytes).ok());
    EXPECT_EQ(readFileBytes(dir.file("a")), bytes);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a"});
}

TEST(AtomicFile, NewFileGetsPermissionsFromTheUmask) {
    TempDir dir;
    const mode_t oldMask = ::umask(022);
    const Status saved = writeFileAtomic(dir.file("a"), kOld);
    ::umask(oldMask);
    ASSERT_TRUE(saved.ok());
    EXPECT_EQ(permissions(dir.file("a")), 0644u); // not mkstemp's 0600
}

TEST(AtomicFile, ReplacingKeepsTheOldPermissions) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomic(dir.file("a"), kOld).ok());
    ASSERT_EQ(::chmod(dir.file("a").c_str(), 0640), 0);
    ASSERT_TRUE(writeFileAtomic(dir.file("a"), manyBytes(5)).ok());
    EXPECT_EQ(permissions(dir.file("a")), 0640u);
}

TEST(AtomicFile, PathWithoutDirectoryUsesTheWorkingDirectory) {
    TempDir dir;
    const auto cwd = std::filesystem::current_path();
    std::filesystem::current_path(dir.path());
    const Status saved = writeFileAtomic("plain", kOld);
    std::filesystem::current_path(cwd);
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    EXPECT_EQ(readFileBytes(dir.file("plain")), kOld);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain"});
}

TEST(AtomicFile, MissingDirectoryIsAClearError) {
    TempDir dir;
    const std::string path = dir.file("missing/a.png");
    const Status saved = writeFileAtomic(path, kOld);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message, path + ": cannot save: directory '" + dir.file("missing") + "' does not exist");
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, ParentThatIsAFileIsAClearError) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomic(dir.file("file"), kOld).ok());
    const Status saved = writeFileAtomic(dir.file("file/a"), kOld);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message,
              dir.file("file/a") + ": cannot save: '" + dir.file("file") + "' is not a directory");
    EXPECT_EQ(readFileBytes(dir.file("file")), kOld);
}

TEST(AtomicFile, TargetThatIsADirectoryIsLeftAlone) {
    TempDir dir;
    std::filesystem::create_directory(dir.file("sub"));
    ASSERT_TRUE(writeFileAtomic(dir.file("sub/keep"), kOld).ok());
    const Status saved = writeFileAtomic(dir.file("sub"), manyBytes(10));
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message, dir.file("sub") + ": cannot save: it is a directory");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});
    EXPECT_EQ(readFileBytes(dir.file("sub/keep")), kOld);
}

TEST(AtomicFile, TrailingSlashIsNotAFileName) {
    TempDir dir;
    const Status saved = writeFileAtomic(dir.path() + "/", kOld);
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message, dir.path() + "/: cannot save: not a file name");
}

TEST(AtomicFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomic(dir.file("a"), kOld).ok());
    Status saved = Ok{};
    {
        FileSizeLimit limit(4096);
        saved = writeFileAtomic(dir.file("a"), manyBytes(1 << 20));
    }
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message, dir.file("a") + ": cannot save: File too large");
    EXPECT_EQ(readFileBytes(dir.file("a")), kOld);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a"});
}

// Files that go together: when the second cannot be written, the first,
// though it could have been, is not replaced either.
TEST(AtomicFiles, OneThatFailsLeavesEveryOldFileAndNoTemporary) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomic(dir.file("a"), kOld).ok());
    ASSERT_TRUE(writeFileAtomic(dir.file("b"), kOld).ok());
    const std::vector<std::uint8_t> small = {'n', 'e', 'w'}, large = manyBytes(1 << 20);
    Status saved = Ok{};
    {
        FileSizeLimit limit(4096);
        const FileBytes files[] = {{dir.file("a"), small}, {dir.file("b"), large}};
        saved = writeFilesAtomic(files);
    }
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message, dir.file("b") + ": cannot save: File too large");
    EXPECT_EQ(readFileBytes(dir.file("a")), kOld);
    EXPECT_EQ(readFileBytes(dir.file("b")), kOld);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a", "b"}));
}

TEST(AtomicFiles, AllArriveWhenAllCanBeWritten) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomic(dir.file("a"), kOld).ok());
    const std::vector<std::uint8_t> one = manyBytes(10), two = manyBytes(20000);
    const FileBytes files[] = {{dir.file("a"), one}, {dir.file("b"), two}};
    ASSERT_TRUE(writeFilesAtomic(files).ok());
    EXPECT_EQ(readFileBytes(dir.file("a")), one);
    EXPECT_EQ(readFileBytes(dir.file("b")), two);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a", "b"}));
}

} // namespace
} // namespace dimple
