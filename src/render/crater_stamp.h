#pragma once
// Presses a crater into the mirror's normal map on the GPU (the seed's
// approach): the mirror's mesh is drawn into the map with each vertex at its
// UV coordinates, so every fragment is one texel and knows its object-space
// point and tangent frame. Within the crater's radius it bends the texel's
// normal into a bowl with a raised rim (sim/crater_profile.h), composed with
// the normal already there, and adds the crater's height to the height
// channel. Only the triangles near the crater are drawn, scissored to their
// texel bounds: a crater costs its footprint, whatever the map's size.

#include "gl/object.h"
#include "render/normal_map.h"
#include "render/texel_patch.h"
#include "sim/crater.h"
#include "sim/crater_footprint.h"
#include "sim/mesh_bvh.h"

namespace dimple::render {

class CraterStamp {
public:
    // The BVH of the mesh the map belongs to (Renderer::mirrorBvh()); it
    // must outlive the stamp.
    explicit CraterStamp(const MeshBvh& bvh);

    // Returns the texels the crater overwrote, as they were: keep it to
    // undo, or drop it. Empty when the crater touches no triangle.
    TexelPatch press(NormalMap& map, const Crater& crater);

private:
    void upload(const std::vector<Vertex>& vertices);

    const MeshBvh* bvh_;
    gl::Program program_;
    gl::Buffer uniforms_;
    gl::Buffer vertices_;
    std::size_t vertexCapacity_ = 0;
    gl::VertexArray vao_;
    gl::Framebuffer framebuffer_;
};

} // namespace dimple::render
