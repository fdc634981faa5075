#pragma once
// A clip encoded on a thread of its own, for the window: a frame handed
// over is copied into one of a fixed number of buffers and the thread
// encodes it. When every buffer is waiting for the encoder, the frame is
// dropped and counted instead: the window never waits for the encoder, and
// the recording's memory is the buffers, allocated once.

#include "video/clip_writer.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace dimple::video {

class ClipRecorder {
public:
    // Prepares the clip (writing nothing yet) and starts the thread.
    static Result<std::unique_ptr<ClipRecorder>> start(const ClipSettings& settings, int buffers);
    ~ClipRecorder();
    ClipRecorder(const ClipRecorder&) = delete;
    ClipRecorder& operator=(const ClipRecorder&) = delete;

    // False when the frame was dropped: every buffer was still queued, or
    // the encoder has failed.
    bool offer(std::span<const std::uint8_t> rgba, RowOrder rows, std::int64_t slot);
    // Encodes what is queued, finishes the file and ends the thread.
    Status stop();

    // The encoder has failed (a full disk): stop() says how.
    bool failed() const;
    int dropped() const { return dropped_; }
    std::size_t bufferBytes() const { return buffers_.size() * frameBytes_; }

private:
    ClipRecorder(std::unique_ptr<ClipWriter> writer, int buffers, std::size_t frameBytes);
    void encodeQueued();

    struct Queued {
        int buffer;
        RowOrder rows;
        std::int64_t slot;
    };
    std::unique_ptr<ClipWriter> writer_;
    std::size_t frameBytes_;
    std::vector<std::vector<std::uint8_t>> buffers_;
    int dropped_ = 0; // the window's thread's alone

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<int> free_;
    std::deque<Queued> queued_;
    bool stopping_ = false;
    std::optional<Error> failure_;
    std::thread thread_;
};

} // namespace dimple::video
