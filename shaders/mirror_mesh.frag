#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "mirror_surface.glsl"
#include "corrected_reflection.glsl"

// A mesh mirror's pixel: the interpolated frame, in which the crater stamp
// wrote the map (tangent_frame.glsl), and then the sphere's shading
// (mirrorColor): the same reflection, corrected from the surface point
// relative to the capture centre, the same grey tint, the same normals view.
// Every pixel searches: the per-block search (mirror_search.frag) is drawn
// for the sphere's quad only.

in vec3 v_world;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;

layout(location = 0) out vec4 o_color;

void main() {
    mat3 frame = tangentFrame(v_normal, v_tangent);
    MirrorPoint m;
    m.world = v_world;
    m.incoming = normalize(v_world - u_view.eye.xyz);
    // Level 0, as the sphere reads it: the map has no mips.
    m.normal = normalize(frame * textureLod(u_normalMap, v_uv, 0.0).xyz);
    m.geometric = frame[2];

    if (int(u_mirror.params.w) == VIEW_NORMALS) {
        vec3 viewNormal = normalize(mat3(u_view.view) * m.normal);
        o_color = vec4(srgbToLinear(viewNormal * 0.5 + 0.5), 0.0);
        return;
    }
    vec3 r = reflect(m.incoming, m.normal);
    vec3 lookup = r;
    if (int(u_mirror.params.z) == REFLECT_CORRECTED)
        lookup = correctedDirection(v_world - u_mirror.centerRadius.xyz, r, SEARCH_TAPS);
    o_color = mirrorColor(m, lookup);
}
