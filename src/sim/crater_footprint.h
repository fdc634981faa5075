#pragma once
// Where a crater lands in the normal map: the triangles it can touch, as
// vertices to rasterise in UV space, and the texel rectangles that bound
// them. Pure geometry, so the CPU tests can check the padding and the seam;
// render::CraterStamp draws what this returns.

#include "scene/mesh.h"
#include "sim/crater.h"
#include "sim/mesh_bvh.h"

#include <glm/glm.hpp>

#include <vector>

namespace dimple {

struct TexelRect {
    int x = 0, y = 0; // lower-left texel, GL order (row 0 is v = 0)
    int width = 0, height = 0;

    long long texels() const { return static_cast<long long>(width) * height; }
    bool operator==(const TexelRect&) const = default;
};

struct CraterFootprint {
    // Triangle list: first the near triangles on a UV border (an edge no
    // other triangle shares) grown by one texel on all sides (padding), then
    // every near triangle as it is. Drawn in this order the exact triangles
    // overwrite the padding wherever the mesh covers a texel, so only texels
    // no triangle covers keep padded values.
    std::vector<Vertex> vertices;
    std::size_t paddedVertices = 0; // the padding's share, at the front (drawn with the rest; the tests look)
    // Bounds, in texels and clipped to the map, of what the stamp may write:
    // the texels of those triangles whose points lie within the crater's
    // reach. One rectangle, or two when the footprint straddles the u wrap
    // (one on each side), so the cost follows the crater's size and not the
    // map's. Empty: the crater touches nothing.
    std::vector<TexelRect> rects;
};

// The crater on the mesh `bvh` was built over; mapSize is the normal map's
// size in texels.
CraterFootprint craterFootprint(const MeshBvh& bvh, const Crater& crater, glm::ivec2 mapSize);

// The triangle (a, b, c), given in texels, with each edge pushed outward by
// the reach of a one-texel square in the edge's normal direction: every
// texel centre within one texel (in x and in y) of the triangle lies inside
// the result. A bilinear lookup anywhere in the triangle reads only such
// texels, so writing them leaves no crack at a UV border. Returns the
// weights of a, b and c for each new corner (they extrapolate: some are
// negative), or false for a triangle with no area in texels.
bool padTriangle(const glm::vec2 (&corners)[3], glm::vec3 (&weights)[3]);

} // namespace dimple
