#include "render/gpu_mesh.h"

#include "bindings.h"

#include <cstddef>
#include <string>

namespace dimple::render {

namespace {

void floatAttribute(GLuint vao, GLuint binding, GLuint location, GLint components, std::size_t offset) {
    glEnableVertexArrayAttrib(vao, location);
    glVertexArrayAttribFormat(vao, location, components, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
    glVertexArrayAttribBinding(vao, location, binding);
}

} // namespace

void describeVertexLayout(GLuint vao) {
    floatAttribute(vao, VBO_MESH, ATTR_POSITION, 3, offsetof(Vertex, position));
    floatAttribute(vao, VBO_MESH, ATTR_NORMAL, 3, offsetof(Vertex, normal));
    floatAttribute(vao, VBO_MESH, ATTR_TANGENT, 4, offsetof(Vertex, tangent));
    floatAttribute(vao, VBO_MESH, ATTR_UV, 2, offsetof(Vertex, uv));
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

GpuMesh::GpuMesh(const Mesh& mesh, std::span<const ModelVertex> extra, std::string_view label) : GpuMesh(mesh, label) {
    extra_ = gl::Buffer::create(std::string(label) + " model vertices");
    glNamedBufferStorage(extra_.id(), static_cast<GLsizeiptr>(extra.size_bytes()), extra.data(), 0);
    const GLuint vao = vao_.id();
    glVertexArrayVertexBuffer(vao, VBO_MODEL, extra_.id(), 0, sizeof(ModelVertex));
    floatAttribute(vao, VBO_MODEL, ATTR_UV1, 2, offsetof(ModelVertex, uv1));
    floatAttribute(vao, VBO_MODEL, ATTR_COLOR, 4, offsetof(ModelVertex, color));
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
