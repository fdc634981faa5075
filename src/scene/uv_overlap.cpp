#include "scene/uv_overlap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dimple {
namespace {

// Edge functions under the top-left rule, so that two triangles sharing an
// edge never both cover a cell centre on it.
struct Edge {
    glm::dvec2 a, b;
    bool inclusive;
};

double edgeValue(const Edge& e, glm::dvec2 p) {
    return (e.b.x - e.a.x) * (p.y - e.a.y) - (e.b.y - e.a.y) * (p.x - e.a.x);
}

bool inside(const Edge& e, glm::dvec2 p) {
    const double w = edgeValue(e, p);
    return w > 0.0 || (w == 0.0 && e.inclusive);
}

} // namespace

float uvOverlapFraction(const Mesh& mesh, int resolution) {
    const auto n = std::size_t(resolution);
    std::vector<std::uint8_t> hits(n * n, 0);
    for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
        glm::dvec2 p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = glm::dvec2(mesh.vertices[mesh.indices[3 * t + std::size_t(k)]].uv) * double(n);
        const double area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        if (area == 0.0) continue;
        // Counter-clockwise in UV, so "inside" is the left of every edge.
        if (area < 0.0) std::swap(p[1], p[2]);
        Edge edges[3];
        for (int k = 0; k < 3; ++k) {
            const glm::dvec2 a = p[k], b = p[(k + 1) % 3];
            // Top edges run left (b.x < a.x on a horizontal edge); left edges run down.
            edges[k] = {a, b, (a.y == b.y && b.x < a.x) || b.y < a.y};
        }
        const glm::dvec2 lo = glm::min(p[0], glm::min(p[1], p[2])), hi = glm::max(p[0], glm::max(p[1], p[2]));
        // Wrapped, as the map's sampler repeats: a cell is indexed modulo the grid.
        // A triangle wider than the map (a tiled UV) is walked over one span of it.
        const long x0 = long(std::floor(lo.x)), y0 = long(std::floor(lo.y));
        const long x1 = std::min(long(std::ceil(hi.x)), x0 + long(n) - 1);
        const long y1 = std::min(long(std::ceil(hi.y)), y0 + long(n) - 1);
        for (long y = y0; y <= y1; ++y)
            for (long x = x0; x <= x1; ++x) {
                const glm::dvec2 centre(double(x) + 0.5, double(y) + 0.5);
                if (!inside(edges[0], centre) || !inside(edges[1], centre) || !inside(edges[2], centre)) continue;
                const auto wrap = [n](long i) { return std::size_t(((i % long(n)) + long(n)) % long(n)); };
                std::uint8_t& cell = hits[wrap(y) * n + wrap(x)];
                cell = std::uint8_t(std::min(cell + 1, 2));
            }
    }
    const auto covered = std::count_if(hits.begin(), hits.end(), [](std::uint8_t h) { return h > 0; });
    const auto twice = std::count(hits.begin(), hits.end(), std::uint8_t{2});
    return covered == 0 ? 0.0f : float(double(twice) / double(covered));
}

} // namespace dimple
