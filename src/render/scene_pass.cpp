#include "render/scene_pass.h"

#include "bindings.h"
#include "core/hash.h"
#include "gl/program.h"
#include "render/shapes.h"

#include <algorithm>
#include <cassert>

namespace dimple::render {

ScenePass::ScenePass()
    : objectProgram_(gl::linkProgram("object program", {"object.vert", "object.frag"})),
      modelProgram_(gl::linkProgram("model program", {"model.vert", "model.frag"})),
      skyProgram_(gl::linkProgram("sky program", {"fullscreen.vert", "sky.frag"})),
      emptyVao_(gl::VertexArray::create("fullscreen vao")) {
    static constexpr const char* kLabels[kBuiltinMeshCount] = {"plane mesh", "box mesh", "sphere mesh"};
    std::vector<LevelledMesh> builtin = builtinMeshes();
    for (std::size_t i = 0; i < builtin.size(); ++i) {
        meshes_.emplace_back(builtin[i].mesh, kLabels[i]);
        builtinLevels_.push_back(std::move(builtin[i].levels));
    }
    rebuildDraws();
}

void ScenePass::rebuildDraws() {
    std::vector<MeshLevels> levels = builtinLevels_;
    levels.insert(levels.end(), models_.levels().begin(), models_.levels().end());
    draws_ = ViewDraws(std::move(levels));
}

const GpuMesh& ScenePass::mesh(std::uint32_t index) const {
    return index < kBuiltinMeshCount ? meshes_[index] : models_.meshes()[index - kBuiltinMeshCount];
}

void ScenePass::update(const Scene& scene, double timeS, std::span<const Object> transient,
                       std::span<const std::uint64_t> transientIds) {
    assert(transientIds.empty() || transientIds.size() == transient.size());
    const bool newModels = models_.sync(scene.models);
    if (newModels) rebuildDraws();
    frame_.clear();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) addShape(frame_, scene.objects[i], timeS, trackedId(i, 0));
    for (std::size_t i = 0; i < transient.size(); ++i)
        addShape(frame_, transient[i], timeS, transientTrackedId(transientIds.empty() ? i : transientIds[i]));
    models_.addInstances(frame_, scene, timeS, kBuiltinMeshCount);
    addLights(frame_, scene);
    instances_.upload(std::span<const InstanceBlock>(frame_.instances));
    materials_.upload(std::span<const MaterialBlock>(frame_.materials));
    const LightListHeader header{glm::uvec4(std::uint32_t(frame_.lights.size()), 0, 0, 0)};
    const std::size_t lightBytes = frame_.lights.size() * sizeof(LightBlock);
    // The block is read as declared, all MAX_LIGHTS entries, whatever the count.
    lights_.reserve(sizeof(header) + MAX_LIGHTS * sizeof(LightBlock));
    lights_.write(0, &header, sizeof(header));
    lights_.write(sizeof(header), frame_.lights.data(), lightBytes);
    // Each view of the frame writes its own region, so no draw waits on a
    // buffer another view's draw still reads.
    regionSize_ = std::max(regionSize_, frame_.instances.size());
    if (visible_.reserve(regionSize_ * kMaxViews * sizeof(std::uint32_t)) || newModels) {
        for (GpuMesh& mesh : meshes_) mesh.attachInstanceIndices(visible_.id());
        models_.attachInstanceIndices(visible_.id());
    }
    nextRegion_ = 0;
}

std::uint64_t ScenePass::lightsLook() const {
    return hashBytes(frame_.lights.data(), frame_.lights.size() * sizeof(LightBlock));
}

std::size_t ScenePass::stage(const View& view) {
    const std::size_t region = std::size_t(nextRegion_++ % kMaxViews) * regionSize_;
    draws_.build(frame_.draws, view);
    const std::vector<std::uint32_t>& visible = draws_.visible();
    visible_.write(region * sizeof(std::uint32_t), visible.data(), visible.size() * sizeof(std::uint32_t));
    return region;
}

long long ScenePass::drawItems(std::size_t first, std::size_t begin, std::size_t end, FrameStats& stats) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    instances_.bindStorage(SSBO_INSTANCES);
    materials_.bindStorage(SSBO_MATERIALS);
    lights_.bindUniform(UBO_LIGHTS);
    GLuint program = 0;
    bool blending = false;
    long long triangles = 0;
    for (std::size_t i = begin; i < end; ++i) {
        const DrawItem& item = draws_.items()[i];
        const bool model = item.mesh >= kBuiltinMeshCount;
        const GLuint wanted = model ? modelProgram_.id() : objectProgram_.id();
        if (wanted != program) glUseProgram(program = wanted);
        if (item.doubleSided)
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        glFrontFace(item.mirrored ? GL_CW : GL_CCW);
        if (item.blended && !blending) {
            // Over what is drawn, without hiding what comes after; the
            // distance the capture keeps stays the opaque surface's.
            blending = true;
            glEnablei(GL_BLEND, 0);
            glBlendFunci(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glDepthMask(GL_FALSE);
        }
        if (model) {
            const ModelMeshBindings& bindings = models_.bindings()[item.mesh - kBuiltinMeshCount];
            for (GLuint t = 0; t < MATERIAL_TEXTURES; ++t) glBindTextureUnit(TEX_MATERIAL + t, bindings.textures[t]);
        }
        const IndexRange range = draws_.levels(item.mesh).lods[item.lod];
        glBindVertexArray(mesh(item.mesh).vao());
        // The base instance offsets the instance attribute, so each item
        // reads its own run of the view's indices. (WebGL2 has no base
        // instance: a port points the attribute at the run instead.)
        glDrawElementsInstancedBaseInstance(GL_TRIANGLES, GLsizei(range.count), GL_UNSIGNED_INT,
                                            reinterpret_cast<const void*>(std::uintptr_t(range.first) * 4),
                                            GLsizei(item.count), GLuint(first + item.firstInstance));
        ++stats.drawCalls;
        triangles += (long long)(range.count / 3) * item.count;
    }
    glFrontFace(GL_CCW);
    if (blending) {
        glDisablei(GL_BLEND, 0);
        glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
    }
    return triangles;
}

long long ScenePass::draw(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    views.bind(UBO_VIEW, view.uniformSlot);
    const std::size_t first = stage(view);
    const std::vector<DrawItem>& items = draws_.items();
    const auto blended = std::find_if(items.begin(), items.end(), [](const DrawItem& item) { return item.blended; });
    const auto opaqueEnd = std::size_t(blended - items.begin());
    // The sky between the opaque and the blended: after the opaque, so that
    // it shades only the pixels they left, and before the blended, which
    // show it through them.
    long long triangles = drawItems(first, 0, opaqueEnd, stats);
    drawSky(stats);
    triangles += drawItems(first, opaqueEnd, items.size(), stats);
    return triangles;
}

void ScenePass::drawSky(FrameStats& stats) {
    // On the far plane: it shades only the pixels no object covered.
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glUseProgram(skyProgram_.id());
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++stats.drawCalls;
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

} // namespace dimple::render
