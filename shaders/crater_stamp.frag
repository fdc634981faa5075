#version 450 core
#include "bindings.h"
#include "tangent_frame.glsl"
#include "crater.glsl"

// The map as it was before this crater, copied out of the texels being
// written: a fragment never reads what another fragment of this draw writes.
layout(binding = TEX_SOURCE) uniform sampler2D u_before;

in vec3 v_position;
in vec3 v_normal;
in vec4 v_tangent;

layout(location = 0) out vec4 o_texel;

// Reoriented normal mapping (Barre-Brisebois and Hill, "Blending in Detail",
// 2012): rotates `detail` from the flat surface onto `base`, as if the crater
// were pressed into the surface the map already describes. A lerp would
// flatten both. A base pointing into the surface has no sensible rotation;
// the clamp only keeps it finite.
vec3 reorient(vec3 base, vec3 detail) {
    vec3 t = base + vec3(0.0, 0.0, 1.0);
    vec3 u = detail * vec3(-1.0, -1.0, 1.0);
    return normalize(t * dot(t, u) / max(t.z, 1e-4) - u);
}

void main() {
    float radius = u_stamp.centerRadius.w;
    float depth = u_stamp.depthSource.x;
    vec3 m = craterOffset(v_position);
    float d = length(m);
    // Beyond the radius the crater changes nothing: leave those texels
    // alone, bit for bit, rather than rewrite them with rounding.
    if (d >= radius) discard;

    // Gradient of d in object space (the elongation's metric is symmetric,
    // so applying it again gives d's gradient), then of h.
    vec3 along = u_stamp.alongStretch.xyz;
    vec3 dd = (m + (1.0 / u_stamp.alongStretch.w - 1.0) * along * dot(m, along)) / max(d, 1e-20);
    vec3 gradient = craterSlope(d, radius, depth) * dd;

    // Height along the surface normal tilts the normal against the height's
    // surface gradient: n' ~ N - grad h, written in this texel's frame.
    mat3 frame = tangentFrame(v_normal, v_tangent);
    vec3 crater = normalize(vec3(-dot(gradient, frame[0]), -dot(gradient, frame[1]), 1.0));

    vec4 before = texelFetch(u_before, ivec2(gl_FragCoord.xy + u_stamp.depthSource.yz), 0);
    o_texel = vec4(reorient(before.xyz, crater), before.a + craterHeight(d, radius, depth));
}
