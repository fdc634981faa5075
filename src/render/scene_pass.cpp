#include "render/scene_pass.h"

#include "bindings.h"
#include "core/color.h"
#include "core/hash.h"
#include "gl/program.h"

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

// Sphere levels: the full mesh, and meshoptimizer's simplifications to a
// quarter and a sixteenth of its triangles, chosen by the radius in pixels a
// sphere has in the view being drawn. On llvmpipe a crowd of full spheres is
// vertex-bound; below these radii the coarser silhouette is within a pixel.
constexpr std::array<float, 2> kSphereLodRatios{0.25f, 0.0625f};
constexpr float kSphereLod1BelowPx = 48.0f;
constexpr float kSphereLod2BelowPx = 12.0f;

bool layeredDrawSupported() { return epoxy_has_gl_extension("GL_ARB_shader_viewport_layer_array"); }

ScenePass::ScenePass(bool layered)
    : objectProgram_(gl::linkProgram("object program", {"object.vert", "object.frag"})),
      skyProgram_(gl::linkProgram("sky program", {"fullscreen.vert", "sky.frag"})),
      emptyVao_(gl::VertexArray::create("fullscreen vao")) {
    const Mesh plane = makePlane(), box = makeBox();
    const LodMesh sphere = buildLods(makeUvSphere(48, 24), kSphereLodRatios);
    meshes_ = {GpuMesh(plane, "plane mesh"), GpuMesh(box, "box mesh"), GpuMesh(sphere.mesh, "sphere mesh")};
    const auto all = [](const Mesh& m) { return IndexRange{0, std::uint32_t(m.indices.size())}; };
    groupRanges_ = {all(plane), all(box), sphere.lods[0], sphere.lods[1], sphere.lods[2]};
    groupShape_ = {int(Shape::Plane), int(Shape::Box), int(Shape::Sphere), int(Shape::Sphere), int(Shape::Sphere)};
    reserve(64);
    if (layered) layeredProgram_ = gl::linkProgram("layered object program", {"object_layered.vert", "object.frag"});
}

int ScenePass::groupOf(std::size_t i, const View& view) const {
    const int shape = i < shapeBegin_[1] ? 0 : i < shapeBegin_[2] ? 1 : 2;
    if (shape != int(Shape::Sphere)) return shape;
    const Sphere& b = tracked_[i].bounds;
    const float distance = glm::distance(b.center, view.eye);
    const float radiusPx = distance > b.radius ? view.focalPx * b.radius / distance : 1e9f;
    return radiusPx >= kSphereLod1BelowPx ? 2 : radiusPx >= kSphereLod2BelowPx ? 3 : 4;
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
    tracked_.clear();
    auto add = [&](const Object& o, int shape) {
        if (static_cast<int>(o.shape) != shape) return;
        const ObjectInstance& inst = instances_.emplace_back(instanceOf(o, timeS));
        tracked_.push_back({{glm::vec3(inst.center), boundingRadius(o)}, hashBytes(&inst, sizeof(inst))});
    };
    for (int shape = 0; shape < kShapes; ++shape) {
        shapeBegin_[std::size_t(shape)] = instances_.size();
        for (const Object& o : scene.objects) add(o, shape);
        for (const Object& o : transient) add(o, shape);
    }
    shapeBegin_[kShapes] = instances_.size();
    reserve(instances_.size());
    nextRegion_ = 0;
}

template <typename Visible>
std::array<std::size_t, ScenePass::kGroups> ScenePass::stage(const View& lodView, Visible&& visible) {
    // Each view of the frame writes its own region, so no draw waits on a
    // buffer another view's draw still reads.
    const std::size_t region = std::size_t(nextRegion_++ % kMaxViews) * capacity_;
    for (auto& group : visible_) group.clear();
    for (std::size_t i = 0; i < instances_.size(); ++i)
        if (visible(tracked_[i].bounds)) visible_[std::size_t(groupOf(i, lodView))].push_back(instances_[i]);
    staging_.clear();
    std::array<std::size_t, kGroups> first{};
    for (int g = 0; g < kGroups; ++g) {
        first[std::size_t(g)] = region + staging_.size();
        staging_.insert(staging_.end(), visible_[std::size_t(g)].begin(), visible_[std::size_t(g)].end());
    }
    if (!staging_.empty())
        glNamedBufferSubData(instanceBuffer_.id(), static_cast<GLintptr>(region * sizeof(ObjectInstance)),
                             static_cast<GLsizeiptr>(staging_.size() * sizeof(ObjectInstance)), staging_.data());
    return first;
}

void ScenePass::drawGroups(const gl::Program& program, const std::array<std::size_t, kGroups>& first, int repeat,
                           FrameStats& stats) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glUseProgram(program.id());
    for (int g = 0; g < kGroups; ++g) {
        const auto count = static_cast<GLsizei>(visible_[std::size_t(g)].size());
        if (count == 0) continue;
        const int shape = groupShape_[std::size_t(g)];
        // Planes are two-sided; boxes and spheres are closed, so culling
        // their back faces is safe and halves their fill.
        if (shape == int(Shape::Plane))
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        const IndexRange range = groupRanges_[std::size_t(g)];
        const GLuint vao = meshes_[std::size_t(shape)].vao();
        glBindVertexArray(vao);
        if (repeat != 1) glVertexArrayBindingDivisor(vao, VBO_INSTANCES, GLuint(repeat));
        glDrawElementsInstancedBaseInstance(GL_TRIANGLES, GLsizei(range.count), GL_UNSIGNED_INT,
                                            reinterpret_cast<const void*>(std::uintptr_t(range.first) * 4),
                                            count * repeat, static_cast<GLuint>(first[std::size_t(g)]));
        if (repeat != 1) glVertexArrayBindingDivisor(vao, VBO_INSTANCES, 1);
        ++stats.drawCalls;
    }
}

void ScenePass::draw(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    views.bind(UBO_VIEW, view.uniformSlot);
    const auto first = stage(view, [&](const Sphere& bounds) { return intersects(view.frustum, bounds); });
    drawGroups(objectProgram_, first, 1, stats);
    drawSky(view, views, stats);
}

void ScenePass::drawLayered(std::span<const View> faces, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    // Every face's view shares the eye, which the shading reads from the view block.
    views.bind(UBO_VIEW, faces.front().uniformSlot);
    // An object in any of the faces is drawn into all of them; the clipper
    // drops what falls outside each.
    const auto first = stage(faces.front(), [&](const Sphere& bounds) {
        for (const View& face : faces)
            if (intersects(face.frustum, bounds)) return true;
        return false;
    });
    drawGroups(*layeredProgram_, first, int(faces.size()), stats);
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
