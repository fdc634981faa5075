#include "render/mirror_mesh_pass.h"

#include "bindings.h"
#include "gl/program.h"
#include "render/mirror_pass.h"

namespace dimple::render {

MirrorMeshPass::MirrorMeshPass()
    : program_(gl::linkProgram("mirror mesh program", {"mirror_mesh.vert", "mirror_mesh.frag"})),
      uniforms_(gl::Buffer::create("mirror mesh uniforms")) {
    glNamedBufferStorage(uniforms_.id(), sizeof(MirrorBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

void MirrorMeshPass::draw(const View& view, const gl::UniformSlots<ViewBlock>& views, const MirrorBlock& block,
                          const GpuMesh& mesh, std::size_t indexCount, GLuint environment, GLuint distances,
                          GLuint normalMap, FrameStats& stats) {
    bindMirrorInputs(view, views, uniforms_.id(), block, environment, distances, normalMap);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    // The outside only, as on the sphere: from inside a closed mirror nothing of it shows.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glUseProgram(program_.id());
    glBindVertexArray(mesh.vao());
    glDrawElements(GL_TRIANGLES, GLsizei(indexCount), GL_UNSIGNED_INT, nullptr);
    ++stats.drawCalls;
}

} // namespace dimple::render
