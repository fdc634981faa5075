#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "mirror_surface.glsl"

// The centre approximation, and the normals view; the corrected lookup has a
// program of its own (mirror_corrected.frag), so that neither pays for the
// other's branch: llvmpipe ran the corrected one's texel fetches even here.

in vec3 v_world;

layout(location = 0) out vec4 o_color;
// The sphere's front lies nearer than the quad it is drawn on.
layout(depth_less) out float gl_FragDepth;

void main() {
    MirrorPoint m;
    if (!mirrorPoint(v_world, m)) discard;
    mirrorNormal(m);
    gl_FragDepth = mirrorDepth(m);

    if (int(u_mirror.params.w) == VIEW_NORMALS) {
        vec3 viewNormal = normalize(mat3(u_view.view) * m.normal);
        // Encoded for display: the present pass turns linear into sRGB, so
        // hand it the linear value whose sRGB code is n * 0.5 + 0.5.
        o_color = vec4(srgbToLinear(viewNormal * 0.5 + 0.5), 0.0);
        return;
    }
    o_color = mirrorColor(m, reflect(m.incoming, m.normal));
}
