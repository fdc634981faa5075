#include "render/mirror_pass.h"

#include "bindings.h"
#include "gl/program.h"

#include <cmath>
#include <stdexcept>

namespace dimple::render {

namespace {

// The reduced-rate search pays for its own pass and for the pixels that still
// search themselves, which lie along the mirror's outline and reflected
// edges: a small mirror is mostly those. It cost the demo's mirror (105
// pixels in radius at 1280x720) 12% more than every pixel searching, and
// saved the close-up's (326 pixels) 8% (process CPU time, README,
// "Mirror pass levers"); this lies between, nearer the demo.
constexpr float kReducedRateRadiusPx = 200.0f;

// The sphere's radius on screen, in pixels, seen from outside it.
float radiusPx(const View& view, glm::vec3 center, float radius) {
    const float d = glm::distance(view.eye, center);
    return view.focalPx * radius / std::sqrt(d * d - radius * radius);
}

} // namespace

MirrorBlock mirrorBlock(const MirrorParams& m, ReflectionMode mode, MirrorView mirrorView) {
    MirrorBlock block;
    block.model = m.model;
    block.centerRadius = glm::vec4(m.captureCenter, m.radius);
    block.params =
        glm::vec4(m.reflectance, m.tint, mode == ReflectionMode::Corrected ? REFLECT_CORRECTED : REFLECT_CENTRE,
                  mirrorView == MirrorView::Normals ? VIEW_NORMALS : VIEW_SHADED);
    block.search = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    return block;
}

MirrorPass::MirrorPass(int searchScale)
    : searchScale_(searchScale), emptyVao_(gl::VertexArray::create("mirror vao")),
      program_(gl::linkProgram("mirror program", {"mirror.vert", "mirror.frag"})),
      correctedProgram_(gl::linkProgram("mirror corrected program", {"mirror.vert", "mirror_corrected.frag"})),
      searchProgram_(gl::linkProgram("mirror search program", {"mirror.vert", "mirror_search.frag"})),
      uniforms_(gl::Buffer::create("mirror uniforms")) {
    glNamedBufferStorage(uniforms_.id(), sizeof(MirrorBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

void bindMirrorInputs(const View& view, const gl::UniformSlots<ViewBlock>& views, GLuint uniforms,
                      const MirrorBlock& block, GLuint environment, GLuint distances, GLuint normalMap) {
    glNamedBufferSubData(uniforms, 0, sizeof(block), &block);
    views.bind(UBO_VIEW, view.uniformSlot);
    glBindBufferBase(GL_UNIFORM_BUFFER, UBO_MIRROR, uniforms);
    glBindTextureUnit(TEX_ENVIRONMENT, environment);
    glBindTextureUnit(TEX_DISTANCE, distances);
    glBindTextureUnit(TEX_NORMAL_MAP, normalMap);
}

bool MirrorPass::draw(const View& view, const gl::UniformSlots<ViewBlock>& views, const MirrorBlock& block,
                      GLuint environment, GLuint distances, GLuint normalMap, GLuint target, glm::ivec2 size,
                      FrameStats& stats) {
    // From inside, no ray meets the sphere's outside, and its outline quad
    // does not exist.
    if (glm::distance(view.eye, glm::vec3(block.centerRadius)) <= block.centerRadius.w * (1.0f + 1e-4f)) return false;
    const bool corrected = block.params.z == REFLECT_CORRECTED && block.params.w == VIEW_SHADED;
    const bool reducedRate =
        corrected && searchScale_ > 1 &&
        radiusPx(view, glm::vec3(block.centerRadius), block.centerRadius.w) >= kReducedRateRadiusPx;
    MirrorBlock drawn = block;
    drawn.search.x = reducedRate ? float(searchScale_) : 1.0f;
    bindMirrorInputs(view, views, uniforms_.id(), drawn, environment, distances, normalMap);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glBindVertexArray(emptyVao_.id());

    if (reducedRate) search(size, stats);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, size.x, size.y);
    // Bound whenever the corrected program draws: it declares the unit.
    glBindTextureUnit(TEX_MIRROR_SEARCH, searchHits_.id());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    drawQuad(corrected ? correctedProgram_.id() : program_.id(), stats);
    return true;
}

// The searches, one per block, into searchHits_; the blocks outside the
// sphere keep -1, which tells the shading pass they were not searched.
void MirrorPass::search(glm::ivec2 size, FrameStats& stats) {
    const glm::ivec2 blocks = (size + searchScale_ - 1) / searchScale_;
    if (blocks != searchSize_) {
        searchSize_ = blocks;
        searchHits_ = gl::Texture::create(GL_TEXTURE_2D, "mirror search hits");
        glTextureStorage2D(searchHits_.id(), 1, GL_R32F, blocks.x, blocks.y);
        searchTarget_ = gl::Framebuffer::create("mirror search");
        glNamedFramebufferTexture(searchTarget_.id(), GL_COLOR_ATTACHMENT0, searchHits_.id(), 0);
        if (glCheckNamedFramebufferStatus(searchTarget_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("mirror search framebuffer is incomplete");
    }
    static constexpr GLfloat kNotSearched[4] = {-1, -1, -1, -1};
    glClearNamedFramebufferfv(searchTarget_.id(), GL_COLOR, 0, kNotSearched);
    glBindFramebuffer(GL_FRAMEBUFFER, searchTarget_.id());
    glViewport(0, 0, blocks.x, blocks.y);
    glDisable(GL_DEPTH_TEST);
    glBindTextureUnit(TEX_MIRROR_SEARCH, 0);
    drawQuad(searchProgram_.id(), stats);
}

void MirrorPass::drawQuad(GLuint program, FrameStats& stats) {
    glUseProgram(program);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    ++stats.drawCalls;
}

} // namespace dimple::render
