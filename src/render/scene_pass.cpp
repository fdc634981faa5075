#include "render/scene_pass.h"

#include "bindings.h"
#include "core/color.h"
#include "core/hash.h"
#include "gl/program.h"
#include "render/shapes.h"

#include <algorithm>

namespace dimple::render {

namespace {

ObjectInstance instanceOf(const Object& o, double timeS) {
    glm::vec3 scale = o.size;
    if (o.shape == Shape::Plane) scale.y = 1.0f;
    if (o.shape == Shape::Sphere) scale = glm::vec3(o.radius);
    ObjectInstance inst;
    inst.center = glm::vec4(objectCenterAt(o, timeS), o.checker ? o.checker->size : 0.0f);
    inst.scale = glm::vec4(scale, o.unlit ? 1.0f : 0.0f);
    inst.color = glm::vec4(srgbToLinear(o.color), 1.0f);
    inst.checker = glm::vec4(o.checker ? srgbToLinear(o.checker->color) : glm::vec3(0.0f), 1.0f);
    return inst;
}

} // namespace

bool layeredDrawSupported() { return epoxy_has_gl_extension("GL_ARB_shader_viewport_layer_array"); }

ScenePass::ScenePass(bool layered)
    : objectProgram_(gl::linkProgram("object program", {"object.vert", "object.frag"})),
      skyProgram_(gl::linkProgram("sky program", {"fullscreen.vert", "sky.frag"})),
      emptyVao_(gl::VertexArray::create("fullscreen vao")) {
    static constexpr const char* kLabels[kBuiltinMeshCount] = {"plane mesh", "box mesh", "sphere mesh"};
    std::vector<LevelledMesh> builtin = builtinMeshes();
    std::vector<MeshLevels> levels;
    for (std::size_t i = 0; i < builtin.size(); ++i) {
        meshes_.emplace_back(builtin[i].mesh, kLabels[i]);
        levels.push_back(std::move(builtin[i].levels));
    }
    draws_ = ViewDraws(std::move(levels));
    reserve(64);
    if (layered) layeredProgram_ = gl::linkProgram("layered object program", {"object_layered.vert", "object.frag"});
}

void ScenePass::reserve(std::size_t objects) {
    if (objects <= capacity_) return;
    capacity_ = std::max(objects, capacity_ * 2);
    instanceBuffer_ = gl::Buffer::create("object instances");
    glNamedBufferStorage(instanceBuffer_.id(), static_cast<GLsizeiptr>(capacity_ * kMaxViews * sizeof(ObjectInstance)),
                         nullptr, GL_DYNAMIC_STORAGE_BIT);
    for (GpuMesh& mesh : meshes_) mesh.attachInstances(instanceBuffer_.id(), sizeof(ObjectInstance));
}

void ScenePass::update(const Scene& scene, double timeS, std::span<const Object> transient) {
    instances_.clear();
    instanceDraws_.clear();
    tracked_.clear();
    auto add = [&](const Object& o) {
        const ObjectInstance& inst = instances_.emplace_back(instanceOf(o, timeS));
        const Sphere bounds{glm::vec3(inst.center), boundingRadius(o)};
        // Planes are two-sided; boxes and spheres are closed, so culling
        // their back faces is safe and halves their fill.
        instanceDraws_.push_back({meshOf(o.shape), o.shape == Shape::Plane, bounds});
        tracked_.push_back({bounds, hashBytes(&inst, sizeof(inst))});
    };
    for (const Object& o : scene.objects) add(o);
    for (const Object& o : transient) add(o);
    reserve(instances_.size());
    nextRegion_ = 0;
}

std::size_t ScenePass::stage(const View& lodView, std::span<const Frustum> visibleIn) {
    // Each view of the frame writes its own region, so no draw waits on a
    // buffer another view's draw still reads.
    const std::size_t region = std::size_t(nextRegion_++ % kMaxViews) * capacity_;
    draws_.build(instanceDraws_, lodView, visibleIn);
    staging_.clear();
    for (std::uint32_t i : draws_.visible()) staging_.push_back(instances_[i]);
    if (!staging_.empty())
        glNamedBufferSubData(instanceBuffer_.id(), static_cast<GLintptr>(region * sizeof(ObjectInstance)),
                             static_cast<GLsizeiptr>(staging_.size() * sizeof(ObjectInstance)), staging_.data());
    return region;
}

void ScenePass::drawItems(const gl::Program& program, std::size_t first, int repeat, FrameStats& stats) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glUseProgram(program.id());
    for (const DrawItem& item : draws_.items()) {
        if (item.doubleSided)
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        const IndexRange range = draws_.levels(item.mesh).lods[item.lod];
        const GLuint vao = meshes_[item.mesh].vao();
        glBindVertexArray(vao);
        if (repeat != 1) glVertexArrayBindingDivisor(vao, VBO_INSTANCES, GLuint(repeat));
        glDrawElementsInstancedBaseInstance(GL_TRIANGLES, GLsizei(range.count), GL_UNSIGNED_INT,
                                            reinterpret_cast<const void*>(std::uintptr_t(range.first) * 4),
                                            GLsizei(item.count) * repeat, GLuint(first + item.firstInstance));
        if (repeat != 1) glVertexArrayBindingDivisor(vao, VBO_INSTANCES, 1);
        ++stats.drawCalls;
    }
}

void ScenePass::draw(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    views.bind(UBO_VIEW, view.uniformSlot);
    drawItems(objectProgram_, stage(view, {&view.frustum, 1}), 1, stats);
    drawSky(view, views, stats);
}

void ScenePass::drawLayered(std::span<const View> faces, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    // Every face's view shares the eye, which the shading reads from the view block.
    views.bind(UBO_VIEW, faces.front().uniformSlot);
    // An object in any of the faces is drawn into all of them; the clipper
    // drops what falls outside each.
    std::array<Frustum, 6> frusta;
    for (std::size_t i = 0; i < faces.size(); ++i) frusta[i] = faces[i].frustum;
    drawItems(*layeredProgram_, stage(faces.front(), {frusta.data(), faces.size()}), int(faces.size()), stats);
}

void ScenePass::drawSky(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    views.bind(UBO_VIEW, view.uniformSlot);
    // Last, on the far plane: it shades only the pixels no object covered.
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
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
