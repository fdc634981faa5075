#version 450 core
#include "common.glsl"

// The samples' mean, encoded to sRGB once.
layout(binding = TEX_SOURCE) uniform sampler2D u_source;
layout(location = 0) out vec4 o_color;

void main() {
    vec4 sum = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0);
    o_color = vec4(linearToSrgb(clamp(sum.rgb / sum.a, 0.0, 1.0)), 1.0);
}
