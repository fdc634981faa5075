#include "gl/dynamic_buffer.h"

#include <algorithm>
#include <cassert>

namespace dimple::gl {

bool DynamicBuffer::reserve(std::size_t bytes) {
    if (bytes <= size_ && buffer_) return false;
    // Never empty: a storage block must be bound to a buffer with a size.
    size_ = std::max({bytes, 2 * size_, std::size_t(256)});
    buffer_ = Buffer::create(label_);
    glNamedBufferStorage(buffer_.id(), static_cast<GLsizeiptr>(size_), nullptr, GL_DYNAMIC_STORAGE_BIT);
    return true;
}

void DynamicBuffer::write(std::size_t offset, const void* data, std::size_t bytes) {
    assert(offset + bytes <= size_);
    if (bytes == 0) return;
    glNamedBufferSubData(buffer_.id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void DynamicBuffer::bindStorage(GLuint binding) const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer_.id());
}

void DynamicBuffer::bindUniform(GLuint binding) const { glBindBufferBase(GL_UNIFORM_BUFFER, binding, buffer_.id()); }

} // namespace dimple::gl
