#include "render/present_pass.h"

#include "bindings.h"
#include "gl/program.h"

namespace dimple::render {

PresentPass::PresentPass()
    : program_(gl::linkProgram("present program", {"fullscreen.vert", "present.frag"})),
      emptyVao_(gl::VertexArray::create("present vao")) {}

void PresentPass::draw(GLuint source, GLuint targetFramebuffer, int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, targetFramebuffer);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    glUseProgram(program_.id());
    glBindTextureUnit(TEX_SOURCE, source);
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace dimple::render
