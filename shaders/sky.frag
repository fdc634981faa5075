#version 450 core
#include "common.glsl"

in vec2 v_ndc;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_distance; // see object.frag

void main() {
    // The far plane is at infinity (w = 0 there), so unproject a point in between.
    vec4 p = u_view.invViewProj * vec4(v_ndc, 0.0, 1.0);
    vec3 dir = p.xyz / p.w - u_view.eye.xyz;
    o_color = vec4(skyRadiance(dir), 1.0);
    o_distance = SKY_DISTANCE;
}
