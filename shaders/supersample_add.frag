#version 450 core
#include "common.glsl"

// One sample of a supersampled frame, added to the sum in linear light:
// the sRGB texture decodes as it is read. Alpha counts the samples, so the
// resolve divides by what was added whatever the renderer left in alpha.
layout(binding = TEX_SOURCE) uniform sampler2D u_source;
layout(location = 0) out vec4 o_color;

void main() {
    o_color = vec4(texelFetch(u_source, ivec2(gl_FragCoord.xy), 0).rgb, 1.0);
}
