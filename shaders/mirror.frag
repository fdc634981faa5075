#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "corrected_reflection.glsl"

layout(binding = TEX_ENVIRONMENT) uniform samplerCube u_environment;
layout(binding = TEX_NORMAL_MAP) uniform sampler2D u_normalMap;

in vec3 v_world;
in vec4 v_tangent;
in vec2 v_uv;

layout(location = 0) out vec4 o_color;

void main() {
    vec3 incoming = normalize(v_world - u_view.eye.xyz);
    // The true sphere under this pixel, not its polygons, whose positions and
    // interpolated normals visibly move reflected edges (the accuracy tests
    // gain 0.4% in the worst scene).
    vec3 surface = spherePoint(incoming);
    mat3 frame = tangentFrame(surface, v_tangent);
    vec3 mapped = texture(u_normalMap, v_uv).xyz;
    // A flat map's (0,0,1) gives back the geometric normal exactly.
    vec3 n = normalize(frame * mapped);

    if (int(u_mirror.params.w) == VIEW_NORMALS) {
        vec3 viewNormal = normalize(mat3(u_view.view) * n);
        // Encoded for display: the present pass turns linear into sRGB, so
        // hand it the linear value whose sRGB code is n * 0.5 + 0.5.
        o_color = vec4(srgbToLinear(viewNormal * 0.5 + 0.5), 0.0);
        return;
    }

    vec3 r = reflect(incoming, n);
    vec3 lookup = r;
    if (int(u_mirror.params.z) == REFLECT_CORRECTED)
        lookup = correctedDirection(surface, r);
    vec3 reflected = textureLod(u_environment, lookup, 0.0).rgb * u_mirror.params.x;

    // The seed's grey: grows with the angle between mapped and geometric normal.
    float departure = acos(clamp(dot(n, frame[2]), -1.0, 1.0)) / (0.5 * 3.14159265);
    float grey = clamp(u_mirror.params.y * departure, 0.0, 1.0);
    vec3 color = mix(reflected, vec3(0.18), grey);
    o_color = vec4(color, distance(v_world, u_view.eye.xyz));
}
