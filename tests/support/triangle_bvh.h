#pragma once
// Nearest ray/triangle hits in double precision over a bounding volume
// hierarchy, for the reference tracer's glTF models. Deliberately its own
// code rather than src/sim/mesh_bvh (float, for picking): the reference
// must not share the mistakes of what it judges.

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace dimple::test {

struct BvhTriangle {
    glm::dvec3 a, b, c; // counter-clockwise seen from the front
};

struct TriangleHit {
    double t;               // along a unit direction: metres
    std::uint32_t triangle; // index into the triangles the tree was built from
    double u, v;            // weights of corners b and c; a's is 1 - u - v
    bool front;             // the ray meets the counter-clockwise side
};

class TriangleBvh {
public:
    explicit TriangleBvh(std::vector<BvhTriangle> triangles);

    // The nearest hit with t in (0, tMax) that `accept` keeps (culling and
    // alpha cut-outs say no there, and the ray goes on to what is behind).
    // Edges count as inside, so a ray through the edge two triangles share
    // cannot slip between them.
    std::optional<TriangleHit> nearest(glm::dvec3 origin, glm::dvec3 dir, double tMax,
                                       const std::function<bool(const TriangleHit&)>& accept) const;

private:
    struct Node {
        glm::dvec3 lo, hi;
        std::uint32_t first = 0; // leaf: first of order_; inner: the left child; the right is next to it
        std::uint32_t count = 0; // 0 for an inner node
    };

    void build(std::uint32_t index, std::uint32_t begin, std::uint32_t end, const std::vector<glm::dvec3>& centroids);

    std::vector<BvhTriangle> triangles_;
    std::vector<std::uint32_t> order_; // triangle indices, grouped by leaf
    std::vector<Node> nodes_;
};

} // namespace dimple::test
