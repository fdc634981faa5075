// readWholeFile on what a person may name instead of a file: it says what
// the thing is, promptly, and never waits on a pipe nobody writes to.

#include "core/read_file.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <thread>

namespace dimple {
namespace {

using test::TempDir;

TEST(ReadWholeFile, ReadsAFile) {
    const TempDir dir;
    std::ofstream(dir.file("a")) << "bytes";
    const auto bytes = readWholeFile(dir.file("a"), 100);
    ASSERT_TRUE(bytes) << bytes.error().message;
    EXPECT_EQ(std::string(bytes->begin(), bytes->end()), "bytes");
}

TEST(ReadWholeFile, RefusesAFileLargerThanAllowedAsItArrives) {
    const TempDir dir;
    std::ofstream(dir.file("a")) << std::string(1000, 'x');
    const auto bytes = readWholeFile(dir.file("a"), 999);
    ASSERT_FALSE(bytes);
    EXPECT_EQ(bytes.error().message, dir.file("a") + ": file is larger than the 999 bytes allowed");
}

TEST(ReadWholeFile, SaysADirectoryIsOne) {
    const TempDir dir;
    const auto bytes = readWholeFile(dir.path(), 100);
    ASSERT_FALSE(bytes);
    EXPECT_EQ(bytes.error().message, dir.path() + ": cannot read: it is a directory");
}

// /dev/zero never ends: read up to the limit, it would take seconds to refuse.
TEST(ReadWholeFile, RefusesADeviceWithoutReadingIt) {
    const auto bytes = readWholeFile("/dev/zero", std::uint64_t(1) << 40);
    ASSERT_FALSE(bytes);
    EXPECT_EQ(bytes.error().message, "/dev/zero: cannot read: it is a device, not a file");
}

// Opening a FIFO for reading waits for a writer; if none ever comes, a plain
// open would hang the program.
TEST(ReadWholeFile, AFifoNobodyWritesToIsRefusedAfterTheWait) {
    const TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0600), 0);
    const auto bytes = readWholeFile(dir.file("fifo"), 100, std::chrono::milliseconds(50));
    ASSERT_FALSE(bytes);
    EXPECT_EQ(bytes.error().message, dir.file("fifo") + ": cannot read: nothing came through this pipe in 50 ms");
}

// A pipe being written, as a shell's <(command) gives: read to its end.
TEST(ReadWholeFile, AFifoBeingWrittenIsReadWhole) {
    const TempDir dir;
    const std::string fifo = dir.file("fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // A read that gave up early would leave the writer to die of SIGPIPE,
    // taking the test binary with it, rather than fail the test.
    std::signal(SIGPIPE, SIG_IGN);
    std::thread writer([&] {
        std::ofstream out(fifo);
        for (int i = 0; i < 1000; ++i) out << "0123456789";
    });
    // The writer's open waits for this read's, so it comes after it, within
    // the default wait; the read then waits for every byte it sends.
    const auto bytes = readWholeFile(fifo, 1 << 20);
    writer.join();
    ASSERT_TRUE(bytes) << bytes.error().message;
    EXPECT_EQ(bytes->size(), 10000u);
}

} // namespace
} // namespace dimple
