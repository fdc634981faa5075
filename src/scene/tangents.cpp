#include "scene/tangents.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <unordered_map>

namespace dimple {
namespace {

struct FaceFrame {
    glm::vec3 tangent{0.0f}; // dP/du, unnormalised; zero when the triangle has no UV area
    float sign = 1.0f;
};

FaceFrame faceFrame(const Vertex& a, const Vertex& b, const Vertex& c) {
    const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
    const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
    const float det = d1.x * d2.y - d2.x * d1.y;
    FaceFrame f;
    f.sign = det < 0.0f ? -1.0f : 1.0f;
    // Scale-free test: a UV area that vanishes against the UV extents.
    const float scale = std::max({glm::dot(d1, d1), glm::dot(d2, d2), 1e-30f});
    if (std::abs(det) > 1e-9f * scale) f.tangent = (d2.y * e1 - d1.y * e2) / det;
    return f;
}

// The part of v in the plane perpendicular to unit n, unit; zero when v has none.
glm::vec3 inPlane(glm::vec3 v, glm::vec3 n) {
    const glm::vec3 p = v - n * glm::dot(n, v);
    const float length = glm::length(p);
    return length > 1e-20f ? p / length : glm::vec3(0.0f);
}

// A file may hold a zero normal; any unit one keeps the frame finite.
glm::vec3 unitNormal(glm::vec3 n) {
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

glm::vec3 anyPerpendicular(glm::vec3 n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

// Corners weld by value, as MikkTSpace's do: vertices a file duplicated
// with the same position, normal and UV share one frame.
struct WeldKey {
    std::array<std::uint32_t, 8> bits;
    float sign;
    bool operator==(const WeldKey&) const = default;
};

WeldKey weldKey(const Vertex& v, float sign) {
    WeldKey key{{}, sign};
    const float values[8] = {v.position.x, v.position.y, v.position.z, v.normal.x,
                             v.normal.y,   v.normal.z,   v.uv.x,       v.uv.y};
    // -0 and +0 are the same place.
    for (int i = 0; i < 8; ++i) key.bits[std::size_t(i)] = std::bit_cast<std::uint32_t>(values[i] + 0.0f);
    return key;
}

struct WeldHash {
    std::size_t operator()(const WeldKey& k) const {
        std::size_t h = k.sign < 0.0f ? 0x9e3779b97f4a7c15ull : 0;
        for (std::uint32_t b : k.bits) h = (h ^ b) * 0x100000001b3ull;
        return h;
    }
};

} // namespace

void generateTangents(Mesh& mesh) {
    const std::size_t corners = mesh.indices.size();
    std::unordered_map<WeldKey, std::uint32_t, WeldHash> groups;
    std::vector<std::uint32_t> groupOf(corners);
    std::vector<glm::vec3> sums;
    std::vector<float> signs;
    for (std::size_t f = 0; f < corners / 3; ++f) {
        const std::uint32_t* idx = &mesh.indices[3 * f];
        const FaceFrame face = faceFrame(mesh.vertices[idx[0]], mesh.vertices[idx[1]], mesh.vertices[idx[2]]);
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = mesh.vertices[idx[k]];
            const auto [it, fresh] = groups.try_emplace(weldKey(v, face.sign), std::uint32_t(sums.size()));
            if (fresh) {
                sums.emplace_back(0.0f);
                signs.push_back(face.sign);
            }
            groupOf[3 * f + std::size_t(k)] = it->second;
            const glm::vec3 n = unitNormal(v.normal);
            const glm::vec3 toNext = inPlane(mesh.vertices[idx[(k + 1) % 3]].position - v.position, n);
            const glm::vec3 toPrev = inPlane(mesh.vertices[idx[(k + 2) % 3]].position - v.position, n);
            const float angle = std::acos(std::clamp(glm::dot(toNext, toPrev), -1.0f, 1.0f));
            sums[it->second] += angle * inPlane(face.tangent, n);
        }
    }

    // One vertex per (original vertex, handedness): the first handedness a
    // vertex meets keeps its index, the other gets a copy.
    std::vector<std::int64_t> firstGroup(mesh.vertices.size(), -1);
    std::unordered_map<std::uint64_t, std::uint32_t> copies;
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t vertex = mesh.indices[c];
        const std::uint32_t group = groupOf[c];
        const Vertex& source = mesh.vertices[vertex];
        const glm::vec3 n = unitNormal(source.normal);
        glm::vec3 t = inPlane(sums[group], n);
        if (t == glm::vec3(0.0f)) t = anyPerpendicular(n);
        const glm::vec4 tangent(t, signs[group]);
        if (firstGroup[vertex] < 0 || signs[std::size_t(firstGroup[vertex])] == signs[group]) {
            firstGroup[vertex] = group;
            mesh.vertices[vertex].tangent = tangent;
            continue;
        }
        const std::uint64_t key = (std::uint64_t(vertex) << 1) | (signs[group] < 0.0f ? 1u : 0u);
        const auto [it, fresh] = copies.try_emplace(key, std::uint32_t(mesh.vertices.size()));
        if (fresh) {
            Vertex copy = source;
            copy.tangent = tangent;
            mesh.vertices.push_back(copy);
        }
        mesh.indices[c] = it->second;
    }
}

} // namespace dimple
