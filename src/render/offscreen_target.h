#pragma once
// An 8-bit sRGB-encoded image to render into when there is no window (and
// for screenshots), read back top row first as image files expect.

#include "gl/object.h"

#include <cstdint>
#include <vector>

namespace dimple::render {

struct RenderTarget {
    GLuint framebuffer = 0; // 0: the window's back buffer
    int width = 0;
    int height = 0;
};

class OffscreenTarget {
public:
    OffscreenTarget(int width, int height);
    RenderTarget target() const { return {framebuffer_.id(), width_, height_}; }

private:
    int width_, height_;
    gl::Texture color_;
    gl::Framebuffer framebuffer_;
};

// RGBA8 pixels of a framebuffer, rows top to bottom. For the window, call it
// before the swap: GL_BACK holds the frame then, GL_FRONT may not.
std::vector<std::uint8_t> readPixels(const RenderTarget& target);

} // namespace dimple::render
