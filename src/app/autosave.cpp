#include "app/autosave.h"

#include "app/xdg_dirs.h"
#include "core/atomic_file.h"
#include "core/hash.h"
#include "core/read_file.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace dimple::app {

namespace {

namespace fs = std::filesystem;

// Larger than any autosave a map dimple loads can make.
constexpr std::uint64_t kMaxAutosaveBytes = std::uint64_t(1) << 30;

bool exists(const std::string& path) {
    std::error_code ec;
    return fs::exists(path, ec);
}

// The autosave's folder may not be there yet: the first write makes it.
Status writeAutosave(const std::string& path, const NormalMapImage& image) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    return saveNormalMap(path, image);
}

} // namespace

std::string autosaveDirectory() { return xdgDirectory("XDG_STATE_HOME", ".local/state"); }

std::string autosavePathFor(const std::string& directory, const std::string& origin, const std::string& workingDir,
                            const std::string& savePath) {
    if (directory.empty()) return legacyAutosavePath(savePath);
    const fs::path base = origin.empty() ? fs::path(workingDir) : fs::path(workingDir) / origin;
    const std::string key = (origin.empty() ? "built-in flat map in " : "") + base.lexically_normal().string();
    const std::string stem = origin.empty() ? "flat" : fs::path(origin).stem().string();
    return fmt::format("{}/{}-{:016x}.autosave.png", directory, stem, hashBytes(key.data(), key.size()));
}

std::optional<std::string> migrateAutosave(const std::string& from, const std::string& to) {
    if (from == to || !exists(from)) return std::nullopt;
    if (exists(to))
        return fmt::format("{} is an autosave from an older dimple; left as it is, since {} is there", from, to);
    std::error_code ec;
    fs::create_directories(fs::path(to).parent_path(), ec);
    fs::rename(from, to, ec);
    // Across file systems a rename fails: copy, atomically, then delete.
    if (ec) {
        auto bytes = readWholeFile(from, kMaxAutosaveBytes);
        Status copied = bytes ? writeFileAtomic(to, *bytes) : Status(bytes.error());
        if (!copied) return fmt::format("{}: cannot move the autosave to {}: {}", from, to, copied.error().message);
        fs::remove(from, ec);
    }
    return fmt::format("moved the autosave {} to {}", from, to);
}

std::string legacyAutosavePath(const std::string& savePath) {
    constexpr std::string_view kPng = ".png";
    if (savePath.size() > kPng.size() && savePath.ends_with(kPng))
        return savePath.substr(0, savePath.size() - kPng.size()) + ".autosave.png";
    return savePath + ".autosave.png";
}

Autosave::~Autosave() {
    if (writing_.valid()) writing_.wait();
}

void Autosave::collect() {
    if (!writing_.valid() || writing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    if (const Status written = writing_.get(); written) {
        fileState_ = writingState_;
    } else {
        std::fprintf(stderr, "dimple: warning: autosave: %s\n", written.error().message.c_str());
        failed_ = true;
    }
}

void Autosave::finish() {
    if (writing_.valid()) writing_.wait();
    collect();
}

void Autosave::tick(AutosaveClock::time_point now, std::uint64_t state, bool unsaved, const Download& download) {
    collect();
    if (failed_) {
        retryAt_ = now + kMaxDelay;
        failed_ = false;
    }
    if (seenState_ != state) {
        if (!pending_) pendingSince_ = now;
        pending_ = true;
        changedAt_ = now;
        seenState_ = state;
    }
    if (!unsaved || fileState_ == state) {
        pending_ = false;
        return;
    }
    if (blocked_ || writing_.valid() || now < retryAt_) return;
    if (now - changedAt_ < kQuiet && now - pendingSince_ < kMaxDelay) return;
    writingState_ = state;
    pending_ = false;
    writing_ =
        std::async(std::launch::async, [path = path_, image = download()] { return writeAutosave(path, image); });
}

Result<bool> Autosave::settle(std::uint64_t state, bool unsaved, const Download& download) {
    finish();
    if (!unsaved || fileState_ == state) return false;
    if (blocked_) return Error{*blocked_};
    if (Status written = writeAutosave(path_, download()); !written) {
        failed_ = true;
        return written.error();
    }
    fileState_ = state;
    return true;
}

Status Autosave::recovered(std::uint64_t state, const Download& download) {
    finish();
    if (Status written = writeAutosave(path_, download()); !written) return written;
    blocked_.reset();
    fileState_ = state;
    return Ok{};
}

void Autosave::mapSaved(const std::string& path) {
    finish();
    remove();
    path_ = path;
    blocked_.reset();
    // Another session's autosave for the new path is not ours to replace.
    if (std::error_code ec; std::filesystem::exists(path_, ec))
        blocked_ = path_ + " is an autosave this window did not restore";
}

void Autosave::remove() {
    if (!fileState_) return;
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    if (ec) std::fprintf(stderr, "dimple: warning: %s: cannot delete: %s\n", path_.c_str(), ec.message().c_str());
    fileState_.reset();
}

} // namespace dimple::app
