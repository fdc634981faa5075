#include "sim/crater_footprint.h"

#include "sim/crater_profile.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace dimple {
namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// UV triangles smaller than this (in texels squared) cover no texel centre a
// lookup could land on; padding them would divide by almost nothing.
constexpr float kMinTexelArea = 1e-6f;

float texelArea(const glm::vec2 (&p)[3]) { return cross2(p[1] - p[0], p[2] - p[0]); }
bool hasTexelArea(const glm::vec2 (&p)[3]) { return std::abs(texelArea(p)) > kMinTexelArea; }

Vertex blend(const Vertex (&v)[3], glm::vec3 w, glm::vec2 mapSize, glm::vec2 texel) {
    Vertex out;
    out.position = w.x * v[0].position + w.y * v[1].position + w.z * v[2].position;
    out.normal = w.x * v[0].normal + w.y * v[1].normal + w.z * v[2].normal;
    const glm::vec3 tangent =
        w.x * glm::vec3(v[0].tangent) + w.y * glm::vec3(v[1].tangent) + w.z * glm::vec3(v[2].tangent);
    out.tangent = glm::vec4(tangent, v[0].tangent.w);
    out.uv = texel / mapSize;
    return out;
}

struct Bounds {
    glm::vec2 min{INFINITY}, max{-INFINITY};
    void grow(glm::vec2 p) { min = glm::min(min, p), max = glm::max(max, p); }
    bool empty() const { return !(min.x <= max.x && min.y <= max.y); }

    TexelRect rect(glm::ivec2 mapSize) const {
        const glm::ivec2 lo = glm::clamp(glm::ivec2(glm::floor(min)), glm::ivec2(0), mapSize);
        const glm::ivec2 hi = glm::clamp(glm::ivec2(glm::ceil(max)), glm::ivec2(0), mapSize);
        return {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
    }
};

// The texels of the triangle's plane (its affine map from texels to
// positions, extended beyond its edges as the padding extends it) whose
// point lies within `reach` of `center`: an ellipse in texel space, whose
// bounds are returned. nullopt where the map has no inverse (a sliver whose
// texels all map onto a line): then only the triangle's own bounds bound it.
// The triangle has area in texels (padTriangle accepted it), so uv inverts.
std::optional<Bounds> reachInTexels(const Vertex (&v)[3], const glm::vec2 (&texel)[3], glm::vec3 center, float reach) {
    const glm::mat2 uv(texel[1] - texel[0], texel[2] - texel[0]);
    // Position = p0 + a * (q - q0), a = [p1 - p0, p2 - p0] * uv^-1.
    const glm::mat2 toEdges = glm::inverse(uv);
    const glm::vec3 e1 = v[1].position - v[0].position, e2 = v[2].position - v[0].position;
    const glm::vec3 au = toEdges[0][0] * e1 + toEdges[0][1] * e2, av = toEdges[1][0] * e1 + toEdges[1][1] * e2;
    const glm::mat2 metric(glm::dot(au, au), glm::dot(au, av), glm::dot(au, av), glm::dot(av, av));
    const float det = glm::determinant(metric);
    if (!(det > 1e-12f * metric[0][0] * metric[1][1])) return std::nullopt;
    const glm::mat2 inverse = glm::inverse(metric);
    const glm::vec3 toCenter = center - v[0].position;
    const glm::vec2 nearest = inverse * glm::vec2(glm::dot(au, toCenter), glm::dot(av, toCenter));
    const glm::vec3 miss = toCenter - (nearest.x * au + nearest.y * av);
    const float spare = reach * reach - glm::dot(miss, miss);
    Bounds b;
    if (spare < 0.0f) return b; // the plane passes beyond reach
    const glm::vec2 half = std::sqrt(spare) * glm::sqrt(glm::vec2(inverse[0][0], inverse[1][1]));
    b.grow(texel[0] + nearest - half);
    b.grow(texel[0] + nearest + half);
    return b;
}

} // namespace

bool padTriangle(const glm::vec2 (&p)[3], glm::vec3 (&weights)[3]) {
    if (!hasTexelArea(p)) return false;
    const float area = texelArea(p);
    // Edge i runs from corner i to i + 1; its line moves out by the support
    // of the square [-1, 1]^2 along its unit outward normal.
    glm::vec2 normal[3];
    float offset[3];
    for (int i = 0; i < 3; ++i) {
        const glm::vec2 e = p[(i + 1) % 3] - p[i];
        normal[i] = glm::normalize(glm::vec2(e.y, -e.x)) * (area > 0.0f ? 1.0f : -1.0f);
        offset[i] = glm::dot(normal[i], p[i]) + std::abs(normal[i].x) + std::abs(normal[i].y);
    }
    for (int i = 0; i < 3; ++i) {
        // Corner i is where the moved edges i - 1 and i meet.
        const int a = (i + 2) % 3;
        const float det = cross2(normal[a], normal[i]);
        const glm::vec2 q =
            (offset[a] * glm::vec2(normal[i].y, -normal[i].x) + offset[i] * glm::vec2(-normal[a].y, normal[a].x)) / det;
        const float w1 = cross2(q - p[0], p[2] - p[0]) / area;
        const float w2 = cross2(p[1] - p[0], q - p[0]) / area;
        weights[i] = {1.0f - w1 - w2, w1, w2};
    }
    return true;
}

CraterFootprint craterFootprint(const MeshBvh& bvh, const Crater& crater, glm::ivec2 mapSize) {
    const Mesh& mesh = bvh.mesh();
    std::vector<std::uint32_t> near;
    bvh.trianglesNear(crater.center, craterReach(crater), near);
    const glm::vec2 size(mapSize);
    CraterFootprint out;
    std::vector<Vertex> exact;
    // Split by which half of the map in u each triangle sits in, in case the
    // footprint turns out to straddle the wrap.
    Bounds all, west, east;
    for (std::uint32_t t : near) {
        Vertex v[3];
        glm::vec2 texel[3];
        for (int i = 0; i < 3; ++i) {
            v[i] = mesh.vertices[mesh.indices[3 * t + i]];
            texel[i] = v[i].uv * size;
        }
        // Inside a chart every texel is some triangle's, and the exact pass
        // writes it: padding there would only double the texels shaded.
        const bool padded = bvh.onUvBorder(t);
        glm::vec3 weights[3];
        if (padded ? !padTriangle(texel, weights) : !hasTexelArea(texel)) continue;
        glm::vec2 q[3];
        Bounds drawn;
        for (int i = 0; i < 3; ++i) {
            q[i] = padded ? weights[i].x * texel[0] + weights[i].y * texel[1] + weights[i].z * texel[2] : texel[i];
            drawn.grow(q[i]);
        }
        // On a fine map a triangle spans many crater widths, and the stamp
        // writes only the texels within reach: only those need bounding.
        // The margin covers rounding in the rasteriser's interpolation.
        if (const auto within = reachInTexels(v, texel, crater.center, craterReach(crater))) {
            drawn.min = glm::max(drawn.min, within->min - 1.0f);
            drawn.max = glm::min(drawn.max, within->max + 1.0f);
            if (drawn.empty()) continue;
        }
        for (int i = 0; i < 3; ++i) {
            if (padded) out.vertices.push_back(blend(v, weights[i], size, q[i]));
            exact.push_back(v[i]);
        }
        Bounds& half = (texel[0].x + texel[1].x + texel[2].x) < 1.5f * size.x ? west : east;
        all.grow(drawn.min), all.grow(drawn.max);
        half.grow(drawn.min), half.grow(drawn.max);
    }
    if (all.empty()) return out;
    out.paddedVertices = out.vertices.size();
    out.vertices.insert(out.vertices.end(), exact.begin(), exact.end());
    if (all.max.x - all.min.x <= 0.5f * size.x) {
        out.rects.push_back(all.rect(mapSize));
    } else {
        for (const Bounds* half : {&west, &east})
            if (!half->empty()) out.rects.push_back(half->rect(mapSize));
    }
    std::erase_if(out.rects, [](const TexelRect& r) { return r.width <= 0 || r.height <= 0; });
    return out;
}

} // namespace dimple
