#include "render/crater_stamp.h"

#include "bindings.h"
#include "gl/program.h"
#include "render/gpu_mesh.h"

#include <algorithm>
#include <cstddef>

namespace dimple::render {

namespace {

// Twin of the Stamp block in shaders/crater.glsl.
struct StampBlock {
    glm::vec4 centerRadius;
    glm::vec4 alongStretch;
    glm::vec4 depthSource; // depth, then the offset from a map texel to its copy
};
static_assert(sizeof(StampBlock) == 3 * 16);

} // namespace

CraterStamp::CraterStamp(const MeshBvh& bvh)
    : bvh_(&bvh), program_(gl::linkProgram("crater stamp program", {"crater_stamp.vert", "crater_stamp.frag"})),
      uniforms_(gl::Buffer::create("crater stamp uniforms")), vao_(gl::VertexArray::create("crater stamp vao")),
      framebuffer_(gl::Framebuffer::create("crater stamp")) {
    glNamedBufferStorage(uniforms_.id(), sizeof(StampBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
    describeVertexLayout(vao_.id());
}

void CraterStamp::upload(const std::vector<Vertex>& vertices) {
    if (vertices.size() > vertexCapacity_) {
        // Grown, never shrunk: a few hundred triangles at most for sane craters.
        vertexCapacity_ = std::max(vertices.size(), 2 * vertexCapacity_);
        vertices_ = gl::Buffer::create("crater stamp vertices");
        glNamedBufferStorage(vertices_.id(), static_cast<GLsizeiptr>(vertexCapacity_ * sizeof(Vertex)), nullptr,
                             GL_DYNAMIC_STORAGE_BIT);
        glVertexArrayVertexBuffer(vao_.id(), VBO_MESH, vertices_.id(), 0, sizeof(Vertex));
    }
    glNamedBufferSubData(vertices_.id(), 0, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data());
}

TexelPatch CraterStamp::press(NormalMap& map, const Crater& crater) {
    const CraterFootprint fp = craterFootprint(*bvh_, crater, {map.width(), map.height()});
    if (fp.rects.empty()) return {};
    // Reading the texels being written needs them elsewhere first. A texture
    // barrier with texelFetch at gl_FragCoord would also do, but only if no
    // texel is drawn twice in one draw, and the padding overlaps by design;
    // the copy costs just the footprint and doubles as the undo record.
    TexelPatch before(map, fp.rects);
    upload(fp.vertices);

    glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, map.writableTexture(), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, map.width(), map.height());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glUseProgram(program_.id());
    glBindVertexArray(vao_.id());
    glBindBufferBase(GL_UNIFORM_BUFFER, UBO_STAMP, uniforms_.id());
    glBindTextureUnit(TEX_SOURCE, before.texture());
    for (std::size_t i = 0; i < before.rects().size(); ++i) {
        const TexelRect& r = before.rects()[i];
        const glm::vec2 toCopy = glm::vec2(before.offset(i)) - glm::vec2(r.x, r.y);
        const StampBlock block{glm::vec4(crater.center, crater.radius), glm::vec4(crater.along, crater.stretch),
                               glm::vec4(crater.depth, toCopy, 0.0f)};
        glNamedBufferSubData(uniforms_.id(), 0, sizeof(block), &block);
        // Each rectangle reads its own copy; where two overlap, both copies
        // hold the same texels, so the second draw writes what the first did.
        glScissor(r.x, r.y, r.width, r.height);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(fp.vertices.size()));
    }
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // An attachment keeps its texture alive: a map replaced by a larger one
    // (up to 1 GiB) would otherwise stay until the next crater.
    glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, 0, 0);
    return before;
}

} // namespace dimple::render
