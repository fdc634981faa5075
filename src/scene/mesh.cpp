#include "scene/mesh.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>

namespace dimple {

Mesh makeUvSphere(int segments, int rings) {
    Mesh mesh;
    mesh.vertices.reserve(static_cast<std::size_t>((segments + 1) * (rings + 1)));
    for (int r = 0; r <= rings; ++r) {
        const float v = static_cast<float>(r) / static_cast<float>(rings);
        const float lat = glm::pi<float>() * (v - 0.5f);
        for (int s = 0; s <= segments; ++s) {
            const float u = static_cast<float>(s) / static_cast<float>(segments);
            // The seam's two copies share one position exactly: sin(2 pi) is not 0 in float.
            const float lon = s == segments ? 0.0f : glm::two_pi<float>() * u;
            // cos(pi / 2) is not 0 in float either: the pole's copies must
            // coincide, or the triangles between them get an area and a
            // facing of their own.
            const float c = r == 0 || r == rings ? 0.0f : std::cos(lat);
            const glm::vec3 n{-c * std::sin(lon), std::sin(lat), -c * std::cos(lon)};
            // d(position)/d(lon) without its cos(lat) factor, so it survives at the poles.
            const glm::vec3 east{-std::cos(lon), 0.0f, std::sin(lon)};
            mesh.vertices.push_back({n, n, glm::vec4(east, 1.0f), {u, v}});
        }
    }
    const auto at = [segments](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            // At a pole one triangle of each quad has no area in space, but
            // it has in the texture: the crater stamp draws it so that every
            // texel the mirror may read belongs to a triangle.
            mesh.indices.insert(mesh.indices.end(), {at(r, s), at(r, s + 1), at(r + 1, s + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(r, s), at(r + 1, s + 1), at(r + 1, s)});
        }
    }
    return mesh;
}

Mesh makeBox() {
    struct Face {
        glm::vec3 normal, tangent, bitangent;
    };
    static constexpr std::array<Face, 6> faces{{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    Mesh mesh;
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (int corner = 0; corner < 4; ++corner) {
            const float su = (corner == 1 || corner == 2) ? 1.0f : 0.0f;
            const float sv = (corner >= 2) ? 1.0f : 0.0f;
            const glm::vec3 p = 0.5f * f.normal + (su - 0.5f) * f.tangent + (sv - 0.5f) * f.bitangent;
            mesh.vertices.push_back({p, f.normal, glm::vec4(f.tangent, 1.0f), {su, sv}});
        }
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

Mesh makePlane() {
    Mesh mesh;
    const glm::vec3 n{0, 1, 0};
    const glm::vec4 t{1, 0, 0, 1};
    mesh.vertices = {
        {{-0.5f, 0, 0.5f}, n, t, {0, 0}},
        {{0.5f, 0, 0.5f}, n, t, {1, 0}},
        {{0.5f, 0, -0.5f}, n, t, {1, 1}},
        {{-0.5f, 0, -0.5f}, n, t, {0, 1}},
    };
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

std::vector<bool> trianglesOnUvBorder(const Mesh& mesh) {
    struct Edge {
        std::uint32_t lo, hi, triangle;
    };
    const std::size_t count = triangleCount(mesh);
    std::vector<Edge> edges;
    edges.reserve(3 * count);
    for (std::size_t t = 0; t < count; ++t)
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = mesh.indices[3 * t + i], b = mesh.indices[3 * t + (i + 1) % 3];
            edges.push_back({std::min(a, b), std::max(a, b), std::uint32_t(t)});
        }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& x, const Edge& y) { return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi; });
    std::vector<bool> border(count, false);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i + 1;
        while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
        if (j - i == 1) border[edges[i].triangle] = true;
        i = j;
    }
    return border;
}

} // namespace dimple
