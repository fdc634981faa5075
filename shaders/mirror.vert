#version 450 core
#include "common.glsl"
#include "mirror.glsl"

// The mirror is drawn as one quad that covers its outline, and each pixel
// finds the sphere under it (mirror.frag). Rasterising the 96x48 mesh cost
// llvmpipe more than shading it: triangles of a few pixels each shade whole
// 4x4 blocks, so most lanes did work no pixel kept (`dimple bench`, static
// scene, 1280x720: mirror_ms 6.4 with the mesh, 3.3 with the quad).
//
// The quad lies in the plane through the centre facing the eye, sized to
// hold the cone of rays that touch the sphere: every such ray crosses that
// plane within d tan(asin(r / d)) of the centre. The pass is not drawn with
// the eye inside the sphere (MirrorPass::draw), so d > r here.

out vec3 v_world;

void main() {
    vec3 center = u_mirror.centerRadius.xyz;
    float r = u_mirror.centerRadius.w;
    vec3 toCenter = center - u_view.eye.xyz;
    float d = length(toCenter);
    vec3 axis = toCenter / d;
    vec3 side = normalize(cross(axis, abs(axis.y) < 0.9 ? vec3(0, 1, 0) : vec3(1, 0, 0)));
    vec3 up = cross(side, axis);
    float half_ = r * d / sqrt(d * d - r * r);
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 2.0 - 1.0;
    v_world = center + half_ * (corner.x * side + corner.y * up);
    gl_Position = u_view.viewProj * vec4(v_world, 1.0);
}
