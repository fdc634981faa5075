#version 450 core
#include "common.glsl"
#include "mirror.glsl"

// A mesh mirror is drawn as its triangles (the sphere finds its exact
// surface per pixel instead: mirror.vert). Its model matrix is rigid
// (scene/mirror_mesh.h bakes the scale into the vertices), so normals and
// tangents turn with it as positions do.

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_TANGENT) in vec4 a_tangent;
layout(location = ATTR_UV) in vec2 a_uv;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;

void main() {
    vec4 world = u_mirror.model * vec4(a_position, 1.0);
    mat3 turn = mat3(u_mirror.model);
    v_world = world.xyz;
    v_normal = turn * a_normal;
    v_tangent = vec4(turn * a_tangent.xyz, a_tangent.w);
    v_uv = a_uv;
    gl_Position = u_view.viewProj * world;
}
