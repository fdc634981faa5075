#pragma once
// A buffer the CPU rewrites each frame, grown when what it must hold
// outgrows it. Immutable storage cannot grow, so growing makes a new
// buffer, at least twice the size, and drops the contents: its id changes,
// and whatever refers to the old one (a VAO's vertex binding) must be told.
//
// The direct-state-access calls stay in here: a port to a GL without them
// (WebGL2) binds and calls glBufferSubData in this file alone.

#include "gl/object.h"

#include <span>
#include <string>

namespace dimple::gl {

class DynamicBuffer {
public:
    DynamicBuffer() = default;
    explicit DynamicBuffer(std::string label) : label_(std::move(label)) {}

    // Room for `bytes`; true when that made a new buffer.
    bool reserve(std::size_t bytes);
    // Within what reserve made room for.
    void write(std::size_t offset, const void* data, std::size_t bytes);
    // Grows to fit and writes from the start.
    template <typename T> void upload(std::span<const T> items) {
        reserve(items.size_bytes());
        write(0, items.data(), items.size_bytes());
    }
    // The whole buffer as shader storage block `binding`.
    void bindStorage(GLuint binding) const;
    // The whole buffer as uniform block `binding`.
    void bindUniform(GLuint binding) const;

    GLuint id() const { return buffer_.id(); }
    std::size_t size() const { return size_; }

private:
    std::string label_;
    Buffer buffer_;
    std::size_t size_ = 0;
};

} // namespace dimple::gl
