#include "render/mirror_pass.h"

#include "bindings.h"
#include "gl/program.h"

namespace dimple::render {

MirrorBlock mirrorBlock(const MirrorParams& m, ReflectionMode mode, MirrorView mirrorView) {
    MirrorBlock block;
    block.model = m.model;
    block.centerRadius = glm::vec4(m.captureCenter, m.radius);
    block.params =
        glm::vec4(m.reflectance, m.tint, mode == ReflectionMode::Corrected ? REFLECT_CORRECTED : REFLECT_CENTRE,
                  mirrorView == MirrorView::Normals ? VIEW_NORMALS : VIEW_SHADED);
    return block;
}

MirrorPass::MirrorPass()
    : emptyVao_(gl::VertexArray::create("mirror vao")),
      program_(gl::linkProgram("mirror program", {"mirror.vert", "mirror.frag"})),
      uniforms_(gl::Buffer::create("mirror uniforms")) {
    glNamedBufferStorage(uniforms_.id(), sizeof(MirrorBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

bool MirrorPass::draw(const View& view, const gl::UniformSlots<ViewBlock>& views, const MirrorBlock& block,
                      GLuint environment, GLuint distances, GLuint normalMap, FrameStats& stats) {
    // From inside, no ray meets the sphere's outside, and its outline quad
    // does not exist.
    if (glm::distance(view.eye, glm::vec3(block.centerRadius)) <= block.centerRadius.w * (1.0f + 1e-4f)) return false;
    glNamedBufferSubData(uniforms_.id(), 0, sizeof(block), &block);
    views.bind(UBO_VIEW, view.uniformSlot);
    glBindBufferBase(GL_UNIFORM_BUFFER, UBO_MIRROR, uniforms_.id());
    glBindTextureUnit(TEX_ENVIRONMENT, environment);
    glBindTextureUnit(TEX_DISTANCE, distances);
    glBindTextureUnit(TEX_NORMAL_MAP, normalMap);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glUseProgram(program_.id());
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    ++stats.drawCalls;
    return true;
}

} // namespace dimple::render
