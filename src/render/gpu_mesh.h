#pragma once
// A Mesh on the GPU: one VAO with the vertex layout every pass uses, so any
// program can draw any mesh.

#include "gl/object.h"
#include "scene/mesh.h"

#include <span>
#include <string_view>

namespace dimple::render {

// Points `vao`'s mesh attributes (ATTR_POSITION..ATTR_UV) at the Vertex
// layout of vertex-buffer binding VBO_MESH.
void describeVertexLayout(GLuint vao);

// What a glTF primitive's vertex has beyond Vertex, in a second buffer
// (binding VBO_MODEL) that the built-in meshes go without.
struct ModelVertex {
    glm::vec2 uv1;
    glm::vec4 color; // linear rgba
};

class GpuMesh {
public:
    GpuMesh() = default;
    GpuMesh(const Mesh& mesh, std::string_view label);
    // A glTF primitive's: `extra` runs parallel to mesh.vertices.
    GpuMesh(const Mesh& mesh, std::span<const ModelVertex> extra, std::string_view label);

    // The per-instance attribute ATTR_INSTANCE_INDEX read from this buffer
    // of uint32 instance indices; baseInstance picks the first.
    void attachInstanceIndices(GLuint buffer);

    GLuint vao() const { return vao_.id(); }

private:
    gl::Buffer vertices_;
    gl::Buffer extra_;
    gl::Buffer indices_;
    gl::VertexArray vao_;
};

} // namespace dimple::render
