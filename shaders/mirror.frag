#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "mirror_surface.glsl"
#include "corrected_reflection.glsl"

layout(binding = TEX_ENVIRONMENT) uniform samplerCube u_environment;

in vec3 v_world;

layout(location = 0) out vec4 o_color;
// The sphere's front lies nearer than the quad it is drawn on.
layout(depth_less) out float gl_FragDepth;

void main() {
    MirrorPoint m;
    if (!mirrorPoint(v_world, m)) discard;
    gl_FragDepth = 0.5 * m.clip.z / m.clip.w + 0.5;

    if (int(u_mirror.params.w) == VIEW_NORMALS) {
        vec3 viewNormal = normalize(mat3(u_view.view) * m.normal);
        // Encoded for display: the present pass turns linear into sRGB, so
        // hand it the linear value whose sRGB code is n * 0.5 + 0.5.
        o_color = vec4(srgbToLinear(viewNormal * 0.5 + 0.5), 0.0);
        return;
    }

    vec3 r = reflect(m.incoming, m.normal);
    vec3 lookup = r;
    if (int(u_mirror.params.z) == REFLECT_CORRECTED) lookup = shadedDirection(m.surface, r);
    vec3 reflected = textureLod(u_environment, lookup, 0.0).rgb * u_mirror.params.x;

    // The seed's grey: grows with the angle between mapped and geometric normal.
    float departure = acos(clamp(dot(m.normal, m.geometric), -1.0, 1.0)) / (0.5 * 3.14159265);
    float grey = clamp(u_mirror.params.y * departure, 0.0, 1.0);
    vec3 color = mix(reflected, vec3(0.18), grey);
    o_color = vec4(color, distance(m.world, u_view.eye.xyz));
}
