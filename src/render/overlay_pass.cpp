#include "render/overlay_pass.h"

#include "gl/program.h"

namespace dimple::render {

OverlayPass::OverlayPass()
    : program_(gl::linkProgram("crosshair program", {"crosshair.vert", "crosshair.frag"})),
      emptyVao_(gl::VertexArray::create("crosshair vao")) {}

void OverlayPass::drawCrosshair(GLuint targetFramebuffer, int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, targetFramebuffer);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE_MINUS_DST_COLOR, GL_ZERO);
    glUseProgram(program_.id());
    glProgramUniform2f(program_.id(), 0, 2.0f / float(width), 2.0f / float(height));
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 12);
    glDisable(GL_BLEND);
}

} // namespace dimple::render
