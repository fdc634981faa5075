#pragma once
// Frames read back for a recording without stalling the window: each
// frame's pixels are copied into one of a ring of pixel-buffer objects, and
// mapped on the CPU a frame or two later, once the GPU has finished the
// copy. glReadPixels into client memory would wait for the whole frame to
// be drawn first.

#include "gl/object.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <span>

namespace dimple::gl {

class PixelReadback {
public:
    // Reads the lower-left `size` of a framebuffer.
    explicit PixelReadback(glm::ivec2 size);
    ~PixelReadback();
    PixelReadback(const PixelReadback&) = delete;
    PixelReadback& operator=(const PixelReadback&) = delete;

    // RGBA8, bottom row first as the GL reads them, and the tag start gave.
    using Take = std::function<void(std::span<const std::uint8_t> rgba, std::int64_t tag)>;

    // Starts copying the framebuffer (0: the window's back buffer). When
    // every buffer is still in flight the oldest is waited for and handed
    // to `take` first; at 3 buffers that takes a GPU three frames behind.
    void start(GLuint framebuffer, std::int64_t tag, const Take& take);
    // Hands every finished copy to `take`, oldest first; with `wait`, the
    // unfinished ones too, waiting for each (when the recording stops).
    void collect(const Take& take, bool wait);

    glm::ivec2 size() const { return size_; }

private:
    static constexpr int kBuffers = 3;
    struct Slot {
        Buffer buffer;
        GLsync fence = nullptr;
        std::int64_t tag = 0;
    };
    // The oldest copy in flight, if the GPU has finished it (or `wait`).
    bool takeOldest(const Take& take, bool wait);

    glm::ivec2 size_;
    std::array<Slot, kBuffers> slots_;
    int oldest_ = 0, inFlight_ = 0;
};

} // namespace dimple::gl
