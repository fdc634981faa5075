#include "app/autosave.h"

#include <cstdio>
#include <filesystem>
#include <string_view>

namespace dimple::app {

std::string autosavePath(const std::string& savePath) {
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
        std::async(std::launch::async, [path = path_, image = download()] { return saveNormalMap(path, image); });
}

Result<bool> Autosave::settle(std::uint64_t state, bool unsaved, const Download& download) {
    finish();
    if (!unsaved || fileState_ == state) return false;
    if (blocked_) return Error{*blocked_};
    if (Status written = saveNormalMap(path_, download()); !written) {
        failed_ = true;
        return written.error();
    }
    fileState_ = state;
    return true;
}

void Autosave::mapSaved(const std::string& savePath) {
    finish();
    remove();
    path_ = autosavePath(savePath);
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
