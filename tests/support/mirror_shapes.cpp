#include "support/mirror_shapes.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>

namespace dimple::test {

int addMirrorMesh(GltfBuilder& b, const Mesh& mesh, MeshAttributes attributes) {
    std::vector<float> positions, normals, tangents, uvs;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
        tangents.insert(tangents.end(), {v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w});
        uvs.insert(uvs.end(), {v.uv.x, 1.0f - v.uv.y});
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    const int position = b.addPositions(positions);
    b.json["accessors"][position]["min"] = {lo.x, lo.y, lo.z};
    b.json["accessors"][position]["max"] = {hi.x, hi.y, hi.z};
    nlohmann::json attrs = {{"POSITION", position}, {"NORMAL", b.addAccessor(normals, "VEC3", kGlFloat)}};
    if (attributes.texcoords) attrs["TEXCOORD_0"] = b.addAccessor(uvs, "VEC2", kGlFloat);
    if (attributes.tangents) attrs["TANGENT"] = b.addAccessor(tangents, "VEC4", kGlFloat);
    return b.addMesh(attrs, b.addAccessor(mesh.indices, "SCALAR", kGlUnsignedInt));
}

Mesh uvSphere(float radius, int segments, int rings) {
    Mesh mesh = makeUvSphere(segments, rings);
    for (Vertex& v : mesh.vertices) v.position *= radius;
    return mesh;
}

Mesh roundedBox(glm::vec3 size, float round, int steps) {
    // The box is its core (size - 2 round) grown by a ball of radius
    // `round`. Each face is a grid on the outer box's face; a grid point q
    // goes to the core point nearest it, then out by `round` towards q:
    // flat in the middle, rounded near the edges, and the faces' border
    // points, being the same q, meet exactly.
    const glm::vec3 core = 0.5f * size - round;
    Mesh mesh;
    for (std::size_t f = 0; f < 6; ++f) {
        // Faces +X, -X, +Y, -Y, +Z, -Z; v up (or towards -Z on the Y faces),
        // u = cross(v, normal) so that v = cross(normal, u): handedness +1.
        const int axis = int(f / 2);
        const float sign = f % 2 == 0 ? 1.0f : -1.0f;
        glm::vec3 normal(0.0f);
        normal[axis] = sign;
        const glm::vec3 v = axis == 1 ? glm::vec3(0.0f, 0.0f, -sign) : glm::vec3(0.0f, 1.0f, 0.0f);
        const struct { glm::vec3 normal, u, v; } face{normal, glm::cross(v, normal), v};
        const auto base = std::uint32_t(mesh.vertices.size());
        // 3 x 2 islands with a margin, so the stamp's border texels stay apart.
        const glm::vec2 cell(float(f % 3) / 3.0f, float(f / 3) / 2.0f);
        for (int j = 0; j <= steps; ++j)
            for (int i = 0; i <= steps; ++i) {
                const glm::vec2 s = glm::vec2(i, j) / float(steps) * 2.0f - 1.0f;
                const glm::vec3 q = (face.normal + s.x * face.u + s.y * face.v) * (0.5f * size);
                const glm::vec3 nearest = glm::clamp(q, -core, core);
                const glm::vec3 out = glm::normalize(q - nearest);
                mesh.vertices.push_back({nearest + round * out, out, glm::vec4(face.u, 1.0f),
                                         cell + (0.05f + 0.9f * (s * 0.5f + 0.5f)) * glm::vec2(1.0f / 3.0f, 0.5f)});
            }
        for (int j = 0; j < steps; ++j)
            for (int i = 0; i < steps; ++i) {
                const auto at = [&](int x, int y) { return base + std::uint32_t(y * (steps + 1) + x); };
                mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
            }
    }
    return mesh;
}

} // namespace dimple::test
