#include "core/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace dimple {

Result<std::vector<std::uint8_t>> readWholeFile(const std::string& path, std::uint64_t maxBytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return Error{path + ": cannot read: " + std::generic_category().message(errno)};
    struct FdGuard {
        int fd;
        ~FdGuard() { ::close(fd); }
    } guard{fd};
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) return Error{path + ": cannot read: it is a directory"};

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
