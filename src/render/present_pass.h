#pragma once
// Encodes the linear HDR frame as sRGB into the target: the window's back
// buffer or an offscreen image. Tone mapping for HDR environments goes here.

#include "gl/object.h"

namespace dimple::render {

class PresentPass {
public:
    PresentPass();
    void draw(GLuint source, GLuint targetFramebuffer, int width, int height);

private:
    gl::Program program_;
    gl::VertexArray emptyVao_;
};

} // namespace dimple::render
