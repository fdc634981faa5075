#version 450 core
#include "common.glsl"

layout(binding = TEX_SOURCE) uniform sampler2D u_source;
layout(location = 0) out vec4 o_color;

void main() {
    vec3 linear = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0).rgb;
    o_color = vec4(linearToSrgb(clamp(linear, 0.0, 1.0)), 1.0);
}
