#include "render/gpu_mesh.h"

#include "bindings.h"

#include <cstddef>
#include <string>

namespace dimple::render {

void describeVertexLayout(GLuint vao) {
    auto attribute = [vao](GLuint location, GLint components, std::size_t offset) {
        glEnableVertexArrayAttrib(vao, location);
        glVertexArrayAttribFormat(vao, location, components, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
        glVertexArrayAttribBinding(vao, location, VBO_MESH);
    };
    attribute(ATTR_POSITION, 3, offsetof(Vertex, position));
    attribute(ATTR_NORMAL, 3, offsetof(Vertex, normal));
    attribute(ATTR_TANGENT, 4, offsetof(Vertex, tangent));
    attribute(ATTR_UV, 2, offsetof(Vertex, uv));
}

GpuMesh::GpuMesh(const Mesh& mesh, std::string_view label)
    : vertices_(gl::Buffer::create(std::string(label) + " vertices")),
      indices_(gl::Buffer::create(std::string(label) + " indices")), vao_(gl::VertexArray::create(label)) {
    glNamedBufferStorage(vertices_.id(), static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                         mesh.vertices.data(), 0);
    glNamedBufferStorage(indices_.id(), static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                         mesh.indices.data(), 0);
    const GLuint vao = vao_.id();
    glVertexArrayVertexBuffer(vao, VBO_MESH, vertices_.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, indices_.id());
    describeVertexLayout(vao);
}

void GpuMesh::attachInstanceIndices(GLuint buffer) {
    const GLuint vao = vao_.id();
    glVertexArrayVertexBuffer(vao, VBO_INSTANCES, buffer, 0, sizeof(std::uint32_t));
    glVertexArrayBindingDivisor(vao, VBO_INSTANCES, 1);
    glEnableVertexArrayAttrib(vao, ATTR_INSTANCE_INDEX);
    glVertexArrayAttribIFormat(vao, ATTR_INSTANCE_INDEX, 1, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(vao, ATTR_INSTANCE_INDEX, VBO_INSTANCES);
}

} // namespace dimple::render
