#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "mirror_surface.glsl"
#include "corrected_reflection.glsl"

// The mirror shaded with the corrected lookup (corrected_reflection.glsl),
// taking up the reduced-rate search where there was one.

in vec3 v_world;

layout(location = 0) out vec4 o_color;
// The sphere's front lies nearer than the quad it is drawn on.
layout(depth_less) out float gl_FragDepth;

void main() {
    MirrorPoint m;
    if (!mirrorPoint(v_world, m)) discard;
    mirrorNormal(m);
    gl_FragDepth = mirrorDepth(m);
    o_color = mirrorColor(m, shadedDirection(m.surface, reflect(m.incoming, m.normal)));
}
