#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <random>
#include <system_error>
#include <utility>
#include <vector>

namespace dimple {
namespace {

std::string describe(int error) { return std::generic_category().message(error); }

Error cannotSave(const std::string& path, const std::string& reason) {
    return Error{path + ": cannot save: " + reason};
}

// The temporary file is removed unless it has been renamed into place, so
// every early return below cleans up after itself.
class PendingFile {
public:
    PendingFile(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
    PendingFile(PendingFile&& other) noexcept
        : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)),
          renamed_(std::exchange(other.renamed_, true)) {}
    PendingFile& operator=(PendingFile&&) = delete;
    ~PendingFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!renamed_) ::unlink(path_.c_str());
    }

    const std::string& path() const { return path_; }
    int fd() const { return fd_; }
    // close() can report a deferred write error (NFS, quotas), so it is checked.
    int close() {
        const int rc = ::close(fd_);
        fd_ = -1;
        return rc;
    }
    void markRenamed() { renamed_ = true; }

private:
    std::string path_;
    int fd_;
    bool renamed_ = false;
};

std::string randomSuffix() {
    static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    thread_local std::mt19937_64 engine{std::random_device{}()};
    std::uniform_int_distribution<std::size_t> pick(0, sizeof kAlphabet - 2);
    std::string suffix(6, ' ');
    for (char& c : suffix) c = kAlphabet[pick(engine)];
    return suffix;
}

// Not mkstemp: it creates the file 0600, and a saved settings file or
// screenshot should get the same permissions as any other file the user makes.
// open(O_EXCL) with mode 0666 lets the kernel apply the umask.
Result<PendingFile> createTemp(const std::string& path, const std::string& dir, const std::string& name) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string tempPath = (std::filesystem::path(dir) / ("." + name + ".tmp-" + randomSuffix())).string();
        const int fd = ::open(tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return PendingFile(std::move(tempPath), fd);
        const int error = errno;
        if (error == EEXIST) continue;
        if (error == ENOENT) return cannotSave(path, "directory '" + dir + "' does not exist");
        if (error == ENOTDIR) return cannotSave(path, "'" + dir + "' is not a directory");
        return cannotSave(path, "cannot create a file in '" + dir + "': " + describe(error));
    }
    return cannotSave(path, "cannot find a free temporary file name in '" + dir + "'");
}

int writeAll(int fd, std::span<const std::uint8_t> bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        bytes = bytes.subspan(static_cast<std::size_t>(n));
    }
    return 0;
}

// Without this the rename itself may not survive a power cut.
int syncDirectory(const std::string& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return errno;
    const int rc = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    // Some file systems cannot sync a directory; the rename is then as safe as they allow.
    return rc == 0 || error == EINVAL ? 0 : error;
}

} // namespace

namespace {

// Written, flushed and closed beside its target, waiting to be renamed over it.
struct StagedFile {
    std::string path, dir;
    PendingFile temp;
};

Result<StagedFile> stage(const FileBytes& file) {
    const std::string& path = file.path;
    const std::filesystem::path target(path);
    const std::string name = target.filename().string();
    if (name.empty() || name == "." || name == "..") return cannotSave(path, "not a file name");
    const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";

    struct stat old {};
    const bool replacing = ::stat(path.c_str(), &old) == 0;
    if (replacing && S_ISDIR(old.st_mode)) return cannotSave(path, "it is a directory");

    Result<PendingFile> created = createTemp(path, dir, name);
    if (!created) return created.error();
    PendingFile& temp = *created;

    // Best effort: a file we cannot chmod is still worth saving.
    if (replacing && S_ISREG(old.st_mode)) (void)::fchmod(temp.fd(), old.st_mode & 07777);

    if (const int error = writeAll(temp.fd(), file.bytes)) return cannotSave(path, describe(error));
    if (::fsync(temp.fd()) != 0) return cannotSave(path, "cannot flush to disk: " + describe(errno));
    if (temp.close() != 0) return cannotSave(path, describe(errno));
    return StagedFile{path, dir, std::move(temp)};
}

Status rename(StagedFile& staged) {
    if (::rename(staged.temp.path().c_str(), staged.path.c_str()) != 0) {
        const int error = errno;
        return cannotSave(staged.path, error == EISDIR ? "it is a directory" : describe(error));
    }
    staged.temp.markRenamed();
    return Ok{};
}

} // namespace

Status writeFileAtomic(const std::string& path, std::span<const std::uint8_t> bytes) {
    const FileBytes file{path, bytes};
    return writeFilesAtomic({&file, 1});
}

Status writeFilesAtomic(std::span<const FileBytes> files) {
    // Every file is written before any is renamed: whatever can fail (a bad
    // path, a full disk) fails while every target still holds its old bytes.
    std::vector<StagedFile> staged;
    staged.reserve(files.size());
    for (const FileBytes& file : files) {
        Result<StagedFile> s = stage(file);
        if (!s) return s.error();
        staged.push_back(std::move(s).value());
    }
    for (StagedFile& s : staged)
        if (Status done = rename(s); !done) return done;
    // Only once every file is in place: a directory that cannot be flushed
    // must not stop the next file's rename.
    for (const StagedFile& s : staged)
        if (const int error = syncDirectory(s.dir))
            return cannotSave(s.path, "the file was replaced, but directory '" + s.dir +
                                          "' cannot be flushed: " + describe(error));
    return Ok{};
}

} // namespace dimple
