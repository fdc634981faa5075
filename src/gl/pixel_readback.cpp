#include "gl/pixel_readback.h"

#include <fmt/format.h>

namespace dimple::gl {

namespace {

// Long enough for any frame a GPU finishes; past it the copy is given up
// on rather than the window hung.
constexpr GLuint64 kWaitNs = 2'000'000'000;

} // namespace

PixelReadback::PixelReadback(glm::ivec2 size) : size_(size) {
    const auto bytes = GLsizeiptr(size.x) * size.y * 4;
    for (int i = 0; i < kBuffers; ++i) {
        Slot& slot = slots_[std::size_t(i)];
        slot.buffer = Buffer::create(fmt::format("recording readback {}", i));
        glNamedBufferStorage(slot.buffer.id(), bytes, nullptr, GL_MAP_READ_BIT | GL_CLIENT_STORAGE_BIT);
    }
}

PixelReadback::~PixelReadback() {
    for (Slot& slot : slots_)
        if (slot.fence) glDeleteSync(slot.fence);
}

void PixelReadback::start(GLuint framebuffer, std::int64_t tag, const Take& take) {
    if (inFlight_ == kBuffers) takeOldest(take, true);
    Slot& slot = slots_[std::size_t((oldest_ + inFlight_) % kBuffers)];
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    if (framebuffer == 0) glReadBuffer(GL_BACK);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, slot.buffer.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, size_.x, size_.y, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    slot.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    slot.tag = tag;
    ++inFlight_;
}

void PixelReadback::collect(const Take& take, bool wait) {
    while (inFlight_ > 0 && takeOldest(take, wait)) {
    }
}

bool PixelReadback::takeOldest(const Take& take, bool wait) {
    Slot& slot = slots_[std::size_t(oldest_)];
    // The flush bit: a fence not yet sent to the GPU would never signal.
    const GLenum status = glClientWaitSync(slot.fence, wait ? GL_SYNC_FLUSH_COMMANDS_BIT : 0, wait ? kWaitNs : 0);
    if (status == GL_TIMEOUT_EXPIRED && !wait) return false;
    glDeleteSync(slot.fence);
    slot.fence = nullptr;
    oldest_ = (oldest_ + 1) % kBuffers;
    --inFlight_;
    if (status == GL_TIMEOUT_EXPIRED || status == GL_WAIT_FAILED) return true;
    const auto bytes = std::size_t(size_.x) * std::size_t(size_.y) * 4;
    const auto* mapped = static_cast<const std::uint8_t*>(
        glMapNamedBufferRange(slot.buffer.id(), 0, GLsizeiptr(bytes), GL_MAP_READ_BIT));
    if (!mapped) return true;
    take({mapped, bytes}, slot.tag);
    glUnmapNamedBuffer(slot.buffer.id());
    return true;
}

} // namespace dimple::gl
