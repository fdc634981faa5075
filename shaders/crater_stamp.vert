#version 450 core
#include "bindings.h"

// The mirror's mesh laid out flat in its texture: each triangle lands on the
// texels that hold its normals, carrying its object-space position and frame.

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_TANGENT) in vec4 a_tangent;
layout(location = ATTR_UV) in vec2 a_uv;

out vec3 v_position;
out vec3 v_normal;
out vec4 v_tangent;

void main() {
    v_position = a_position;
    v_normal = a_normal;
    v_tangent = a_tangent;
    gl_Position = vec4(a_uv * 2.0 - 1.0, 0.0, 1.0);
}
