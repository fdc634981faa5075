#pragma once
// One buffer holding N copies of a std140 block, each at the alignment the
// driver asks for, so passes that draw several views (the six cube faces)
// bind a range instead of re-uploading between draws.

#include "gl/object.h"

#include <string_view>

namespace dimple::gl {

class UniformSlotsBase {
public:
    UniformSlotsBase() = default;
    UniformSlotsBase(std::string_view label, std::size_t blockSize, int slots);
    void write(int slot, const void* data);
    void bind(GLuint binding, int slot) const;

private:
    Buffer buffer_;
    int slots_ = 0;
    GLsizeiptr blockSize_ = 0;
    GLsizeiptr stride_ = 0;
};

template <typename Block> class UniformSlots : public UniformSlotsBase {
public:
    UniformSlots() = default;
    UniformSlots(std::string_view label, int slots) : UniformSlotsBase(label, sizeof(Block), slots) {}
    void write(int slot, const Block& block) { UniformSlotsBase::write(slot, &block); }
};

} // namespace dimple::gl
