#include "render/scene_pass.h"

#include "bindings.h"
#include "core/color.h"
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

ScenePass::ScenePass()
    : meshes_{GpuMesh(makePlane(), "plane mesh"), GpuMesh(makeBox(), "box mesh"),
              GpuMesh(makeUvSphere(48, 24), "sphere mesh")},
      objectProgram_(gl::linkProgram("object program", {"object.vert", "object.frag"})),
      skyProgram_(gl::linkProgram("sky program", {"fullscreen.vert", "sky.frag"})),
      emptyVao_(gl::VertexArray::create("fullscreen vao")) {
    reserve(64);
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
    bounds_.clear();
    auto add = [&](const Object& o, int shape) {
        if (static_cast<int>(o.shape) != shape) return;
        instances_.push_back(instanceOf(o, timeS));
        bounds_.push_back({glm::vec3(instances_.back().center), boundingRadius(o)});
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

void ScenePass::draw(const View& view, const gl::UniformSlots<ViewBlock>& views, FrameStats& stats) {
    views.bind(UBO_VIEW, view.uniformSlot);

    // Each view of the frame writes its own region, so no draw waits on a
    // buffer another view's draw still reads.
    const std::size_t region = std::size_t(nextRegion_++ % kMaxViews) * capacity_;
    visible_.clear();
    std::array<std::size_t, kShapes + 1> begin{};
    for (int shape = 0; shape < kShapes; ++shape) {
        begin[std::size_t(shape)] = visible_.size();
        for (std::size_t i = shapeBegin_[std::size_t(shape)]; i < shapeBegin_[std::size_t(shape) + 1]; ++i)
            if (intersects(view.frustum, bounds_[i])) visible_.push_back(instances_[i]);
    }
    begin[kShapes] = visible_.size();
    if (!visible_.empty())
        glNamedBufferSubData(instanceBuffer_.id(), static_cast<GLintptr>(region * sizeof(ObjectInstance)),
                             static_cast<GLsizeiptr>(visible_.size() * sizeof(ObjectInstance)), visible_.data());

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    // Planes are two-sided; boxes and spheres are closed, so culling their
    // back faces is safe and halves their fill.
    glDisable(GL_BLEND);
    glUseProgram(objectProgram_.id());
    for (int shape = 0; shape < kShapes; ++shape) {
        const auto first = begin[std::size_t(shape)];
        const auto count = static_cast<GLsizei>(begin[std::size_t(shape) + 1] - first);
        if (count == 0) continue;
        if (shape == static_cast<int>(Shape::Plane)) glDisable(GL_CULL_FACE);
        else glEnable(GL_CULL_FACE);
        const GpuMesh& mesh = meshes_[std::size_t(shape)];
        glBindVertexArray(mesh.vao());
        glDrawElementsInstancedBaseInstance(GL_TRIANGLES, mesh.indexCount(), GL_UNSIGNED_INT, nullptr, count,
                                            static_cast<GLuint>(region + first));
        ++stats.drawCalls;
    }

    // Last, on the far plane: it shades only the pixels no object covered.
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
