#include "render/present_pass.h"

namespace dimple::render {

void PresentPass::draw(GLuint source, GLuint targetFramebuffer, int width, int height) {
    // Off, the blit copies codes as they are. On, it would decode the sRGB
    // source to linear and write that into the linear RGBA8 target.
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_SCISSOR_TEST);
    glBlitNamedFramebuffer(source, targetFramebuffer, 0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                           GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, targetFramebuffer);
    glViewport(0, 0, width, height);
}

} // namespace dimple::render
