#pragma once
// Triangle meshes on the CPU: the one vertex layout every pass and the picker
// share, so a mesh loaded from a file later can replace the generated ones.

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace dimple {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec4 tangent; // xyz along +u; w = handedness, bitangent = w * cross(normal, tangent)
    glm::vec2 uv;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // triangle list, counter-clockwise seen from outside
};

// Unit sphere in a latitude/longitude layout. u runs east from the seam at -Z,
// so the texture's centre faces +Z; v runs from the south pole (0) to the
// north pole (1), matching an image whose top row is north. Normals and
// tangents are analytic: the tangent (east) is defined even at the poles, and
// the seam's duplicated vertices carry identical frames, so nothing in the
// tangent frame jumps where the texture wraps.
Mesh makeUvSphere(int segments, int rings);

// Unit cube centred at the origin (extents 1), with per-face normals.
Mesh makeBox();

// Unit square in the XZ plane centred at the origin, normal +Y.
Mesh makePlane();

// The corners of one triangle, for code that walks a mesh triangle by triangle.
struct Triangle {
    glm::vec3 a, b, c;
};
inline Triangle triangle(const Mesh& mesh, std::size_t i) {
    return {mesh.vertices[mesh.indices[3 * i]].position, mesh.vertices[mesh.indices[3 * i + 1]].position,
            mesh.vertices[mesh.indices[3 * i + 2]].position};
}
inline std::size_t triangleCount(const Mesh& mesh) { return mesh.indices.size() / 3; }

// Per triangle, whether one of its edges belongs to no other triangle: an
// edge of a UV chart (or of the mesh), beyond which the texels belong to no
// triangle. Edges are told apart by vertex index, as a mesh that splits its
// vertices where the UVs jump (a seam) shares them everywhere else.
std::vector<bool> trianglesOnUvBorder(const Mesh& mesh);

} // namespace dimple
