#include "app/save_guard.h"

#include "core/atomic_file.h"
#include "core/read_file.h"

#include <fmt/format.h>

#include <filesystem>

namespace dimple::app {

namespace {

namespace fs = std::filesystem;

// Past the largest normal map dimple writes (64 Mi texels of 16-bit RGBA,
// before compression), so any map it saved can be kept.
constexpr std::uint64_t kMaxBackupBytes = std::uint64_t(1) << 30;

std::string key(const std::string& path) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    return (ec ? fs::path(path) : absolute).lexically_normal().string();
}

bool exists(const std::string& path) {
    std::error_code ec;
    return fs::exists(path, ec);
}

// "dir/map.png" with `tag` -> "dir/map<tag>.png".
std::string tagged(const std::string& path, const std::string& tag) {
    const fs::path p(path);
    return (p.parent_path() / (p.stem().string() + tag + p.extension().string())).string();
}

} // namespace

std::string backupPath(const std::string& path) { return tagged(path, ".1"); }

std::string freeNameBeside(const std::string& path) {
    for (int n = 2;; ++n)
        if (std::string name = tagged(path, fmt::format("-{}", n)); !exists(name)) return name;
}

void SaveGuard::loaded(const std::string& path) {
    if (!path.empty()) loaded_.insert(key(path));
}

bool SaveGuard::mayReplace(const std::string& path) const {
    return !exists(path) || loaded_.contains(key(path)) || wrote(path);
}

bool SaveGuard::wrote(const std::string& path) const { return written_.contains(key(path)); }

Status SaveGuard::write(const std::string& path, std::span<const std::uint8_t> bytes) {
    if (exists(path) && !wrote(path)) {
        const std::string backup = backupPath(path);
        const auto kept = [&]() -> Status {
            auto previous = readWholeFile(path, kMaxBackupBytes);
            if (!previous) return previous.error();
            return writeFileAtomic(backup, *previous);
        }();
        if (!kept)
            return Error{fmt::format("{}: not saved, since its previous version cannot be kept as {}: {}", path, backup,
                                     kept.error().message)};
    }
    if (Status saved = writeFileAtomic(path, bytes); !saved) return saved;
    written_.insert(key(path));
    return Ok{};
}

} // namespace dimple::app
