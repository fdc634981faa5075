#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "mirror_surface.glsl"
#include "corrected_reflection.glsl"

// The corrected search at reduced rate (MirrorPass): one search per block of
// the frame's pixels, kept as where along its reflected ray it met the
// scene, for the shading pass to take up (shadedDirection).

in vec3 v_world;

layout(location = 0) out float o_hit;

void main() {
    MirrorPoint m;
    if (!mirrorPoint(v_world, m)) discard;
    mirrorNormal(m);
    vec3 r = reflect(m.incoming, m.normal);
    o_hit = rayParameter(m.surface, r, correctedDirection(m.surface, r, SEARCH_TAPS));
}
