#include "core/read_file.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace dimple {

Result<std::vector<std::uint8_t>> readWholeFile(const std::string& path, std::uint64_t maxBytes,
                                                std::chrono::milliseconds pipeWait) {
    // A device is refused unopened: opening one can have effects of its own
    // (a tape rewinds, a line hangs up), and /dev/zero would be read up to
    // the limit first. fstat below catches a device swapped in meanwhile.
    const auto isDevice = [](mode_t mode) { return S_ISCHR(mode) || S_ISBLK(mode); };
    const Error device{path + ": cannot read: it is a device, not a file"};
    struct stat named {};
    if (::stat(path.c_str(), &named) == 0 && isDevice(named.st_mode)) return device;
    // Opening a FIFO blocks until a writer comes, which may be never: it is
    // opened without blocking, then waited on for a bounded time below.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return Error{path + ": cannot read: " + std::generic_category().message(errno)};
    struct FdGuard {
        int fd;
        ~FdGuard() { ::close(fd); }
    } guard{fd};
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) return Error{path + ": cannot read: it is a directory"};
    if (isDevice(st.st_mode)) return device;
    if (S_ISFIFO(st.st_mode)) {
        pollfd ready{fd, POLLIN, 0};
        const int waitMs = int(std::chrono::duration_cast<std::chrono::milliseconds>(pipeWait).count());
        int n;
        while ((n = ::poll(&ready, 1, waitMs)) < 0 && errno == EINTR) {
        }
        if (n < 0) return Error{path + ": cannot read: " + std::generic_category().message(errno)};
        if (n == 0)
            return Error{path + ": cannot read: nothing came through this pipe in " + std::to_string(waitMs) + " ms"};
    }
    // Reads block again: a pipe being written is read to its end.
    if (const int flags = ::fcntl(fd, F_GETFL); flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);

    std::vector<std::uint8_t> bytes;
    if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) <= maxBytes)
        bytes.reserve(static_cast<std::size_t>(st.st_size));
    std::uint8_t chunk[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return Error{path + ": cannot read: " + std::generic_category().message(errno)};
        if (n == 0) return bytes;
        if (bytes.size() + static_cast<std::size_t>(n) > maxBytes)
            return Error{path + ": file is larger than the " + std::to_string(maxBytes) + " bytes allowed"};
        bytes.insert(bytes.end(), chunk, chunk + n);
    }
}

} // namespace dimple
