#include "support/triangle_bvh.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace dimple::test {

namespace {

// Few enough that a leaf costs about one box test, many enough that the tree stays shallow.
constexpr std::uint32_t kLeafTriangles = 4;

// Möller-Trumbore, both faces.
std::optional<TriangleHit> hitTriangle(const BvhTriangle& tri, glm::dvec3 origin, glm::dvec3 dir) {
    const glm::dvec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0) return std::nullopt; // parallel, or a zero-area triangle
    const double inv = 1.0 / det;
    const glm::dvec3 s = origin - tri.a;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) * inv;
    if (v < 0.0 || u + v > 1.0) return std::nullopt;
    const double t = glm::dot(e2, q) * inv;
    if (!(t > 0.0)) return std::nullopt;
    // det = -dir . (e1 x e2): positive when the ray runs against the counter-clockwise normal.
    return TriangleHit{t, 0, u, v, det > 0.0};
}

// Entry distance into the box, or infinity when the ray misses it before tMax.
double enterBox(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 origin, glm::dvec3 invDir, double tMax) {
    double tNear = 0.0, tFar = tMax;
    for (int i = 0; i < 3; ++i) {
        double t0 = (lo[i] - origin[i]) * invDir[i], t1 = (hi[i] - origin[i]) * invDir[i];
        // A direction parallel to the slab gives 0 * inf = NaN for an origin on its face: count that as inside.
        if (t0 != t0) t0 = -std::numeric_limits<double>::infinity();
        if (t1 != t1) t1 = std::numeric_limits<double>::infinity();
        if (t0 > t1) std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1);
    }
    return tNear <= tFar ? tNear : std::numeric_limits<double>::infinity();
}

} // namespace

TriangleBvh::TriangleBvh(std::vector<BvhTriangle> triangles) : triangles_(std::move(triangles)) {
    if (triangles_.empty()) return;
    order_.resize(triangles_.size());
    std::iota(order_.begin(), order_.end(), 0u);
    std::vector<glm::dvec3> centroids;
    centroids.reserve(triangles_.size());
    for (const BvhTriangle& t : triangles_) centroids.push_back((t.a + t.b + t.c) / 3.0);
    nodes_.reserve(2 * triangles_.size() / kLeafTriangles + 1);
    nodes_.emplace_back();
    build(0, 0, std::uint32_t(order_.size()), centroids);
}

void TriangleBvh::build(std::uint32_t index, std::uint32_t begin, std::uint32_t end,
                        const std::vector<glm::dvec3>& centroids) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    glm::dvec3 cLo = lo, cHi = hi;
    for (std::uint32_t i = begin; i < end; ++i) {
        const BvhTriangle& t = triangles_[order_[i]];
        lo = glm::min(glm::min(lo, t.a), glm::min(t.b, t.c));
        hi = glm::max(glm::max(hi, t.a), glm::max(t.b, t.c));
        cLo = glm::min(cLo, centroids[order_[i]]);
        cHi = glm::max(cHi, centroids[order_[i]]);
    }
    nodes_[index].lo = lo, nodes_[index].hi = hi;
    const glm::dvec3 extent = cHi - cLo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    if (end - begin <= kLeafTriangles || extent[axis] == 0.0) {
        nodes_[index].first = begin, nodes_[index].count = end - begin;
        return;
    }
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
    const std::uint32_t left = std::uint32_t(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[index].first = left;
    build(left, begin, mid, centroids);
    build(left + 1, mid, end, centroids);
}

std::optional<TriangleHit> TriangleBvh::nearest(glm::dvec3 origin, glm::dvec3 dir, double tMax,
                                                const std::function<bool(const TriangleHit&)>& accept) const {
    std::optional<TriangleHit> best;
    if (nodes_.empty()) return best;
    const glm::dvec3 invDir = 1.0 / dir;
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
        const Node& node = nodes_[stack.back()];
        stack.pop_back();
        const double limit = best ? best->t : tMax;
        if (enterBox(node.lo, node.hi, origin, invDir, limit) == std::numeric_limits<double>::infinity()) continue;
        if (node.count == 0) {
            // The nearer child last, so it is taken first and its hits prune the other.
            const std::uint32_t l = node.first, r = node.first + 1;
            const bool leftFirst = enterBox(nodes_[l].lo, nodes_[l].hi, origin, invDir, limit) <=
                                   enterBox(nodes_[r].lo, nodes_[r].hi, origin, invDir, limit);
            stack.push_back(leftFirst ? r : l);
            stack.push_back(leftFirst ? l : r);
            continue;
        }
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            std::optional<TriangleHit> hit = hitTriangle(triangles_[order_[i]], origin, dir);
            if (!hit || hit->t >= (best ? best->t : tMax)) continue;
            hit->triangle = order_[i];
            if (accept(*hit)) best = hit;
        }
    }
    return best;
}

} // namespace dimple::test
