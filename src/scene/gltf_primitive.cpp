#include "scene/gltf_primitive.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace dimple {

std::vector<std::uint32_t> triangulate(GltfMode mode, const std::vector<std::uint32_t>& v) {
    std::vector<std::uint32_t> out;
    if (mode == GltfMode::Triangles) {
        out.assign(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 3 * 3));
        return out;
    }
    if (v.size() < 3) return out;
    out.reserve((v.size() - 2) * 3);
    for (std::size_t i = 0; i + 2 < v.size(); ++i) {
        if (mode == GltfMode::TriangleStrip)
            out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
        else
            out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    }
    return out;
}

namespace {

template <typename T> void unshare(std::vector<T>& attribute, const std::vector<std::uint32_t>& indices) {
    if (attribute.empty()) return;
    std::vector<T> out;
    out.reserve(indices.size());
    for (const std::uint32_t i : indices) out.push_back(attribute[i]);
    attribute = std::move(out);
}

} // namespace

void giveFlatNormals(GltfPrimitive& p) {
    unshare(p.positions, p.indices);
    unshare(p.texcoords0, p.indices);
    unshare(p.texcoords1, p.indices);
    unshare(p.colors, p.indices);
    p.tangents.clear();
    p.normals.resize(p.positions.size());
    for (std::size_t t = 0; t + 2 < p.positions.size(); t += 3) {
        const glm::vec3 n = glm::cross(p.positions[t + 1] - p.positions[t], p.positions[t + 2] - p.positions[t]);
        const float length = glm::length(n);
        const glm::vec3 normal = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
        std::fill_n(p.normals.begin() + std::ptrdiff_t(t), 3, normal);
    }
    for (std::uint32_t i = 0; i < p.indices.size(); ++i) p.indices[i] = i;
}

void computeBounds(GltfPrimitive& p) {
    if (p.positions.empty()) {
        p.boundsMin = p.boundsMax = glm::vec3(0.0f);
        return;
    }
    p.boundsMin = p.boundsMax = p.positions.front();
    for (const glm::vec3& q : p.positions) {
        p.boundsMin = glm::min(p.boundsMin, q);
        p.boundsMax = glm::max(p.boundsMax, q);
    }
}

} // namespace dimple
