#include "sim/mesh_bvh.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace dimple {
namespace {

constexpr int kBins = 12;
constexpr std::uint32_t kMaxLeaf = 8; // a larger node splits even when SAH would rather not
constexpr int kMaxDepth = 60;         // bounds the traversal stack below
constexpr int kStackSize = 64;

bool isFinite(glm::vec3 v) { return glm::all(glm::lessThan(glm::abs(v), glm::vec3(INFINITY))); } // false for NaN

// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection" (JCGT 2013).
// The ray is sheared so it runs along +z; each triangle edge then gets a 2D
// edge function whose value depends only on the edge's two vertices, so two
// triangles sharing an edge see exactly opposite values and a ray through the
// edge lands in at least one of them. Möller-Trumbore has no such guarantee.
struct ShearedRay {
    glm::vec3 origin;
    int kx, ky, kz;
    float sx, sy, sz;

    explicit ShearedRay(const Ray& ray) : origin(ray.origin) {
        const glm::vec3 a = glm::abs(ray.direction);
        kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        sz = 1.0f / ray.direction[kz];
        sx = ray.direction[kx] * sz;
        sy = ray.direction[ky] * sz;
    }
};

struct TriangleHit {
    float t, b1, b2;
};

bool intersect(const ShearedRay& r, const Triangle& tri, float tMin, float tMax, TriangleHit& hit) {
    const glm::vec3 a = tri.a - r.origin, b = tri.b - r.origin, c = tri.c - r.origin;
    const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
    const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
    const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
    float u = cx * by - cy * bx; // weight of a: edge b-c
    float v = ax * cy - ay * cx; // weight of b: edge c-a
    float w = bx * ay - by * ax; // weight of c: edge a-b
    if (u == 0.0f || v == 0.0f || w == 0.0f) {
        // A zero may be float cancellation of a ray just off the edge; double
        // settles which side, the same way for both triangles of the edge.
        u = static_cast<float>(double(cx) * by - double(cy) * bx);
        v = static_cast<float>(double(ax) * cy - double(ay) * cx);
        w = static_cast<float>(double(bx) * ay - double(by) * ax);
    }
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
    const float det = u + v + w;
    if (det == 0.0f) return false; // the ray lies in the triangle's plane
    const float t = (u * a[r.kz] + v * b[r.kz] + w * c[r.kz]) * r.sz / det;
    if (!(t >= tMin && t <= tMax)) return false;
    hit = {t, v / det, w / det};
    return true;
}

// Slab test; returns the entry distance, or INFINITY for a miss. An axis the
// ray does not move along gives 0 * inf = NaN when the origin lies on that
// slab's plane; std::max(acc, x) and std::min(acc, x) keep acc when x is NaN,
// which is right: such an axis does not constrain t.
struct SlabRay {
    glm::vec3 origin, invDir;
    std::array<bool, 3> negative;

    float enter(const glm::vec3& min, const glm::vec3& max, float tMin, float tMax) const {
        float tNear = tMin, tFar = tMax;
        for (int i = 0; i < 3; ++i) {
            const float lo = ((negative[i] ? max[i] : min[i]) - origin[i]) * invDir[i];
            const float hi = ((negative[i] ? min[i] : max[i]) - origin[i]) * invDir[i];
            tNear = std::max(tNear, lo);
            tFar = std::min(tFar, hi);
        }
        // Ize, "Robust BVH Ray Traversal" (JCGT 2013): widen by 2 gamma(3) so
        // rounding cannot cull a box whose triangle the ray grazes.
        constexpr float widen = 1.0f + 2.0f * 3.0f * std::numeric_limits<float>::epsilon();
        return tNear <= tFar * widen ? tNear : INFINITY;
    }
};

glm::vec3 closestOnSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
    const glm::vec3 ab = b - a;
    const float length2 = glm::dot(ab, ab);
    return length2 > 0.0f ? a + ab * glm::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : a;
}

glm::vec3 closestPoint(glm::vec3 p, const Triangle& tri) {
    const glm::vec3 ab = tri.b - tri.a, ac = tri.c - tri.a, ap = p - tri.a;
    // A triangle without area (at a UV sphere's poles) is its longest edge;
    // the regions below would divide zero by zero for it.
    const glm::vec3 bc = tri.c - tri.b;
    if (glm::cross(ab, ac) == glm::vec3(0.0f)) {
        const float lab = glm::dot(ab, ab), lac = glm::dot(ac, ac), lbc = glm::dot(bc, bc);
        if (lab >= lac && lab >= lbc) return closestOnSegment(p, tri.a, tri.b);
        return lac >= lbc ? closestOnSegment(p, tri.a, tri.c) : closestOnSegment(p, tri.b, tri.c);
    }
    // Ericson, "Real-Time Collision Detection" 5.1.5: find the Voronoi region of p.
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return tri.a;
    const glm::vec3 bp = p - tri.b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return tri.b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return tri.a + ab * (d1 / (d1 - d3));
    const glm::vec3 cp = p - tri.c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return tri.c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return tri.a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && d4 - d3 >= 0.0f && d5 - d6 >= 0.0f)
        return tri.b + (tri.c - tri.b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denom = 1.0f / (va + vb + vc);
    return tri.a + ab * (vb * denom) + ac * (vc * denom);
}

} // namespace

struct MeshBvh::Box {
    glm::vec3 min{INFINITY};
    glm::vec3 max{-INFINITY};
    void grow(glm::vec3 p) { min = glm::min(min, p), max = glm::max(max, p); }
    void grow(const Box& b) { min = glm::min(min, b.min), max = glm::max(max, b.max); }
    glm::vec3 centre() const { return 0.5f * (min + max); }
    float area() const {
        const glm::vec3 e = max - min;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

MeshBvh::MeshBvh(const Mesh& mesh) : mesh_(&mesh), uvBorder_(trianglesOnUvBorder(mesh)) {
    const std::size_t count = triangleCount(mesh);
    std::vector<Box> boxes(count); // per mesh triangle, so the build never walks the index buffer
    order_.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const Triangle t = triangle(mesh, i);
        boxes[i].grow(t.a), boxes[i].grow(t.b), boxes[i].grow(t.c);
        order_.push_back(static_cast<std::uint32_t>(i));
    }
    if (order_.empty()) return;
    nodes_.reserve(2 * order_.size());
    nodes_.push_back({});
    build(0, 0, static_cast<std::uint32_t>(order_.size()), 0, boxes);
    triangles_.reserve(order_.size());
    for (std::uint32_t i : order_) triangles_.push_back(triangle(mesh, i));
}

void MeshBvh::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth,
                    const std::vector<Box>& boxes) {
    Box bounds, centroidBounds;
    for (std::uint32_t i = begin; i < end; ++i) {
        bounds.grow(boxes[order_[i]]);
        centroidBounds.grow(boxes[order_[i]].centre());
    }
    const std::uint32_t count = end - begin;
    nodes_[node] = {bounds.min, begin, bounds.max, count};
    if (count <= 2 || depth >= kMaxDepth) return;

    // Binned SAH (Wald 2007): score kBins - 1 planes per axis over the
    // triangles' box centres.
    int bestAxis = -1, bestSplit = 0;
    float bestCost = INFINITY;
    const glm::vec3 extent = centroidBounds.max - centroidBounds.min;
    const auto binOf = [&](glm::vec3 c, int axis) {
        const float f = (c[axis] - centroidBounds.min[axis]) / extent[axis];
        return std::min(kBins - 1, static_cast<int>(f * kBins));
    };
    for (int axis = 0; axis < 3; ++axis) {
        if (!(extent[axis] > 0.0f)) continue;
        std::array<Box, kBins> bins;
        std::array<std::uint32_t, kBins> counts{};
        for (std::uint32_t i = begin; i < end; ++i) {
            const Box& box = boxes[order_[i]];
            const int bin = binOf(box.centre(), axis);
            bins[bin].grow(box);
            ++counts[bin];
        }
        std::array<float, kBins> rightCost{}; // rightCost[s]: bins s.. as one child
        Box right;
        std::uint32_t rightCount = 0;
        for (int s = kBins - 1; s > 0; --s) {
            right.grow(bins[s]), rightCount += counts[s];
            rightCost[s] = rightCount ? float(rightCount) * right.area() : INFINITY;
        }
        Box left;
        std::uint32_t leftCount = 0;
        for (int s = 1; s < kBins; ++s) {
            left.grow(bins[s - 1]), leftCount += counts[s - 1];
            const float cost = leftCount ? float(leftCount) * left.area() + rightCost[s] : INFINITY;
            if (cost < bestCost) bestCost = cost, bestAxis = axis, bestSplit = s;
        }
    }
    if (bestAxis < 0) return; // every centroid coincides
    // Costs in triangle tests: one for the extra node, then SAH-weighted children.
    const float splitCost = 1.0f + bestCost / bounds.area();
    if (splitCost >= float(count) && count <= kMaxLeaf) return;

    const auto mid = std::partition(order_.begin() + begin, order_.begin() + end,
                                    [&](std::uint32_t i) { return binOf(boxes[i].centre(), bestAxis) < bestSplit; });
    const auto split = static_cast<std::uint32_t>(mid - order_.begin());
    if (split == begin || split == end) return;
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[node].first = left, nodes_[node].count = 0;
    build(left, begin, split, depth + 1, boxes);
    build(left + 1, split, end, depth + 1, boxes);
}

std::optional<MeshHit> MeshBvh::firstHit(const Ray& ray, float tMin, float tMax) const {
    const glm::vec3 d = ray.direction;
    if (nodes_.empty() || !(tMin <= tMax) || d == glm::vec3(0.0f)) return std::nullopt;
    if (!isFinite(d) || !isFinite(ray.origin)) return std::nullopt;

    const ShearedRay sheared(ray);
    const SlabRay slab{ray.origin, 1.0f / d, {std::signbit(d.x), std::signbit(d.y), std::signbit(d.z)}};
    TriangleHit best{tMax, 0.0f, 0.0f};
    std::uint32_t bestSlot = UINT32_MAX;

    struct Entry {
        std::uint32_t node;
        float entry;
    } stack[kStackSize]; // left uninitialised: zeroing it costs as much as a short traversal
    int size = 0;
    stack[size++] = {0, -INFINITY}; // the root's box is the children's union: test those instead
    while (size > 0) {
        const Entry top = stack[--size];
        if (top.entry > best.t) continue; // a nearer hit was found after this was pushed
        const Node& node = nodes_[top.node];
        if (node.count > 0) {
            for (std::uint32_t s = node.first; s < node.first + node.count; ++s)
                if (intersect(sheared, triangles_[s], tMin, best.t, best)) bestSlot = s;
            continue;
        }
        Entry child[2];
        for (std::uint32_t c = 0; c < 2; ++c) {
            const Node& n = nodes_[node.first + c];
            child[c] = {node.first + c, slab.enter(n.min, n.max, tMin, best.t)};
        }
        if (child[1].entry < child[0].entry) std::swap(child[0], child[1]);
        // Push the farther first so the nearer is popped, and searched, first.
        if (child[1].entry != INFINITY) stack[size++] = child[1];
        if (child[0].entry != INFINITY) stack[size++] = child[0];
    }
    if (bestSlot == UINT32_MAX) return std::nullopt;

    const std::uint32_t tri = order_[bestSlot];
    const Vertex& v0 = mesh_->vertices[mesh_->indices[3 * tri]];
    const Vertex& v1 = mesh_->vertices[mesh_->indices[3 * tri + 1]];
    const Vertex& v2 = mesh_->vertices[mesh_->indices[3 * tri + 2]];
    const float b0 = 1.0f - best.b1 - best.b2;
    const glm::vec3 n = b0 * v0.normal + best.b1 * v1.normal + best.b2 * v2.normal;
    const glm::vec3 faceNormal = glm::cross(v1.position - v0.position, v2.position - v0.position);
    MeshHit hit;
    hit.t = best.t;
    hit.triangle = tri;
    hit.barycentric = {best.b1, best.b2};
    hit.position = b0 * v0.position + best.b1 * v1.position + best.b2 * v2.position;
    // Opposing vertex normals can cancel; the face normal is then the honest answer.
    hit.normal = glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::normalize(faceNormal);
    hit.uv = b0 * v0.uv + best.b1 * v1.uv + best.b2 * v2.uv;
    hit.frontFacing = glm::dot(faceNormal, d) < 0.0f;
    return hit;
}

void MeshBvh::trianglesNear(glm::vec3 center, float radius, std::vector<std::uint32_t>& out) const {
    out.clear();
    if (nodes_.empty() || !(radius >= 0.0f)) return;
    const float r2 = radius * radius;
    std::uint32_t stack[kStackSize];
    int size = 0;
    stack[size++] = 0;
    while (size > 0) {
        const Node& node = nodes_[stack[--size]];
        const glm::vec3 gap = glm::clamp(center, node.min, node.max) - center;
        if (glm::dot(gap, gap) > r2) continue;
        if (node.count == 0) {
            stack[size++] = node.first;
            stack[size++] = node.first + 1;
            continue;
        }
        for (std::uint32_t s = node.first; s < node.first + node.count; ++s) {
            const glm::vec3 e = closestPoint(center, triangles_[s]) - center;
            if (glm::dot(e, e) <= r2) out.push_back(order_[s]);
        }
    }
    std::sort(out.begin(), out.end());
}

glm::vec3 MeshBvh::boundsMin() const { return nodes_.empty() ? glm::vec3(0.0f) : nodes_[0].min; }
glm::vec3 MeshBvh::boundsMax() const { return nodes_.empty() ? glm::vec3(0.0f) : nodes_[0].max; }

} // namespace dimple
