#pragma once
// File-system fixtures for tests: a fresh directory under the system temp
// dir, removed with everything in it when the test ends; and a way to make
// a save fail half-way.

#include <sys/resource.h>

#include <csignal>
#include <cstdint>
#include <string>
#include <vector>

namespace dimple::test {

class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::string& path() const { return path_; }
    // path()/name; nothing is created.
    std::string file(const std::string& name) const;
    // The directory's entries, sorted: for checking that nothing was left behind.
    std::vector<std::string> entries() const;

private:
    std::string path_;
};

// While it lives, writes that would grow a file past `bytes` fail with EFBIG.
// Tests run as root, where a read-only mode does not stop a write; a file
// size limit does.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes);
    ~FileSizeLimit();
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

private:
    rlimit old_{};
    void (*oldHandler_)(int) = SIG_DFL;
};

// The whole file, or empty if it cannot be read.
std::vector<std::uint8_t> readFileBytes(const std::string& path);

} // namespace dimple::test
