#include "gl/uniform_slots.h"

#include <cassert>

namespace dimple::gl {

UniformSlotsBase::UniformSlotsBase(std::string_view label, std::size_t blockSize, int slots)
    : buffer_(Buffer::create(label)), slots_(slots), blockSize_(static_cast<GLsizeiptr>(blockSize)) {
    GLint alignment = 256;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
    stride_ = (blockSize_ + alignment - 1) / alignment * alignment;
    glNamedBufferStorage(buffer_.id(), stride_ * slots, nullptr, GL_DYNAMIC_STORAGE_BIT);
}

void UniformSlotsBase::write(int slot, const void* data) {
    assert(slot >= 0 && slot < slots_);
    glNamedBufferSubData(buffer_.id(), stride_ * slot, blockSize_, data);
}

void UniformSlotsBase::bind(GLuint binding, int slot) const {
    assert(slot >= 0 && slot < slots_);
    glBindBufferRange(GL_UNIFORM_BUFFER, binding, buffer_.id(), stride_ * slot, blockSize_);
}

} // namespace dimple::gl
