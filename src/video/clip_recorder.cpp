#include "video/clip_recorder.h"

#include <algorithm>

namespace dimple::video {

Result<std::unique_ptr<ClipRecorder>> ClipRecorder::start(const ClipSettings& settings, int buffers) {
    auto writer = prepareClip(settings);
    if (!writer) return writer.error();
    const std::size_t frameBytes = std::size_t(settings.size.x) * std::size_t(settings.size.y) * 4;
    std::unique_ptr<ClipRecorder> recorder(new ClipRecorder(std::move(writer).value(), buffers, frameBytes));
    recorder->thread_ = std::thread([r = recorder.get()] { r->encodeQueued(); });
    return recorder;
}

ClipRecorder::ClipRecorder(std::unique_ptr<ClipWriter> writer, int buffers, std::size_t frameBytes)
    : writer_(std::move(writer)), frameBytes_(frameBytes),
      buffers_(std::size_t(buffers), std::vector<std::uint8_t>(frameBytes)) {
    for (int i = 0; i < buffers; ++i) free_.push_back(i);
}

ClipRecorder::~ClipRecorder() {
    if (thread_.joinable()) (void)stop();
}

bool ClipRecorder::offer(std::span<const std::uint8_t> rgba, RowOrder rows, std::int64_t slot) {
    int buffer = -1;
    {
        const std::lock_guard lock(mutex_);
        if (!failure_ && !free_.empty()) {
            buffer = free_.back();
            free_.pop_back();
        }
    }
    if (buffer < 0) {
        ++dropped_;
        return false;
    }
    // Copied outside the lock: the encoder keeps working meanwhile.
    std::copy_n(rgba.begin(), std::min(rgba.size(), frameBytes_), buffers_[std::size_t(buffer)].begin());
    {
        const std::lock_guard lock(mutex_);
        queued_.push_back({buffer, rows, slot});
    }
    wake_.notify_one();
    return true;
}

void ClipRecorder::encodeQueued() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return stopping_ || !queued_.empty(); });
        if (queued_.empty()) return; // stopping, and all encoded
        const Queued next = queued_.front();
        queued_.pop_front();
        lock.unlock();
        Status added = writer_->add(buffers_[std::size_t(next.buffer)], next.rows, next.slot);
        lock.lock();
        free_.push_back(next.buffer);
        if (!added) {
            failure_ = added.error();
            queued_.clear();
            return;
        }
    }
}

bool ClipRecorder::failed() const {
    const std::lock_guard lock(mutex_);
    return failure_.has_value();
}

Status ClipRecorder::stop() {
    {
        const std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) thread_.join();
    if (failure_) return *failure_;
    return writer_->finish();
}

} // namespace dimple::video
