#version 450 core
#include "common.glsl"
#include "mirror.glsl"

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_TANGENT) in vec4 a_tangent;
layout(location = ATTR_UV) in vec2 a_uv;

out vec3 v_world;
out vec4 v_tangent;
out vec2 v_uv;

void main() {
    vec4 world = u_mirror.model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_tangent = vec4(mat3(u_mirror.model) * a_tangent.xyz, a_tangent.w);
    v_uv = a_uv;
    gl_Position = u_view.viewProj * world;
}
