#pragma once
// Exact ray/mesh picking over a bounding volume hierarchy, in the mesh's
// object space: the crosshair ray that places a crater, swept projectile
// segments, and the triangles a crater of some radius can touch. Callers move
// rays into object space with the inverse model matrix; t is then unchanged
// because the direction is transformed too, not renormalised.

#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace dimple {

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction; // need not be unit; a segment p0..p1 is {p0, p1 - p0} with t in [0, 1]
};

struct MeshHit {
    float t;                // along the ray, in units of `direction`: position ~ origin + t * direction
    std::uint32_t triangle; // index into mesh.indices / 3
    glm::vec2 barycentric;  // (b1, b2), the weights of the triangle's vertices 1 and 2; b0 = 1 - b1 - b2
    glm::vec3 position;     // interpolated from the vertices, so it lies on the triangle
    glm::vec3 normal;       // interpolated vertex normal, normalised
    glm::vec2 uv;           // interpolated
    bool frontFacing;       // the ray arrived from the side the counter-clockwise winding faces
};

class MeshBvh {
public:
    // Keeps a pointer to `mesh`, which must outlive the BVH and not change;
    // rebuild after editing positions. Zero-area triangles no ray can hit
    // are kept: they are still near things (a UV sphere's polar slivers hold
    // texels of its map).
    explicit MeshBvh(const Mesh& mesh);

    // The nearest hit with t in [tMin, tMax]. Both faces count, so an origin
    // inside a closed mesh hits the inside of the exit face; an origin on the
    // surface hits at t = 0 unless tMin excludes it. A zero or non-finite
    // direction never hits. Watertight: a ray through an edge or vertex
    // shared by neighbours (same positions bit for bit) cannot slip between.
    std::optional<MeshHit> firstHit(const Ray& ray, float tMin = 0.0f, float tMax = INFINITY) const;

    // Replaces `out` with the triangles that have any point within `radius`
    // of `center`, in ascending order.
    void trianglesNear(glm::vec3 center, float radius, std::vector<std::uint32_t>& out) const;

    const Mesh& mesh() const { return *mesh_; }
    // trianglesOnUvBorder, worked out once with the tree.
    bool onUvBorder(std::uint32_t triangle) const { return uvBorder_[triangle]; }

    // Bounds of the triangles kept; both zero for a mesh with none.
    glm::vec3 boundsMin() const;
    glm::vec3 boundsMax() const;

private:
    struct Node {
        glm::vec3 min;
        std::uint32_t first; // a leaf's first slot in triangles_; an interior node's left child (right is +1)
        glm::vec3 max;
        std::uint32_t count; // triangles in a leaf; 0 for an interior node
    };

    struct Box;
    void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth, const std::vector<Box>& boxes);

    const Mesh* mesh_;
    std::vector<Node> nodes_;          // nodes_[0] is the root; empty when no triangle was kept
    std::vector<std::uint32_t> order_; // mesh triangle index per slot; a leaf owns contiguous slots
    std::vector<Triangle> triangles_;  // positions per slot, copied so traversal reads one array
    std::vector<bool> uvBorder_;       // per mesh triangle
};

} // namespace dimple
