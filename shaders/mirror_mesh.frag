#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "corrected_reflection.glsl"

// A mesh mirror's pixel: the interpolated frame, in which the crater stamp
// wrote the map (tangent_frame.glsl), and then the sphere's shading: the
// same reflection, corrected from the surface point relative to the capture
// centre, the same grey tint, the same normals view.

layout(binding = TEX_ENVIRONMENT) uniform samplerCube u_environment;
layout(binding = TEX_NORMAL_MAP) uniform sampler2D u_normalMap;

in vec3 v_world;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;

layout(location = 0) out vec4 o_color;

void main() {
    mat3 frame = tangentFrame(v_normal, v_tangent);
    // Level 0, as the sphere reads it: the map has no mips.
    vec3 n = normalize(frame * textureLod(u_normalMap, v_uv, 0.0).xyz);

    if (int(u_mirror.params.w) == VIEW_NORMALS) {
        vec3 viewNormal = normalize(mat3(u_view.view) * n);
        o_color = vec4(srgbToLinear(viewNormal * 0.5 + 0.5), 0.0);
        return;
    }

    vec3 incoming = normalize(v_world - u_view.eye.xyz);
    vec3 r = reflect(incoming, n);
    vec3 lookup = r;
    if (int(u_mirror.params.z) == REFLECT_CORRECTED)
        lookup = correctedDirection(v_world - u_mirror.centerRadius.xyz, r);
    vec3 reflected = textureLod(u_environment, lookup, 0.0).rgb * u_mirror.params.x;

    float departure = acos(clamp(dot(n, frame[2]), -1.0, 1.0)) / (0.5 * 3.14159265);
    float grey = clamp(u_mirror.params.y * departure, 0.0, 1.0);
    o_color = vec4(mix(reflected, vec3(0.18), grey), distance(v_world, u_view.eye.xyz));
}
