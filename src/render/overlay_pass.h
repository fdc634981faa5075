#pragma once
// What is drawn over the finished frame in the window: the crosshair that
// marks where Space dents the mirror.

#include "gl/object.h"

namespace dimple::render {

class OverlayPass {
public:
    OverlayPass();
    void drawCrosshair(GLuint targetFramebuffer, int width, int height);

private:
    gl::Program program_;
    gl::VertexArray emptyVao_;
};

} // namespace dimple::render
