#version 450 core
#include "common.glsl"
#include "mirror.glsl"
#include "corrected_reflection.glsl"

layout(binding = TEX_ENVIRONMENT) uniform samplerCube u_environment;
layout(binding = TEX_NORMAL_MAP) uniform sampler2D u_normalMap;

in vec3 v_world;

layout(location = 0) out vec4 o_color;
// The sphere's front lies nearer than the quad it is drawn on.
layout(depth_less) out float gl_FragDepth;

void main() {
    vec3 incoming = normalize(v_world - u_view.eye.xyz);
    vec3 surface;
    if (!spherePoint(incoming, surface)) discard;
    vec3 world = u_mirror.centerRadius.xyz + surface;
    vec4 clip = u_view.viewProj * vec4(world, 1.0);
    // In front of the near plane, as the clipper would have it.
    if (clip.z < -clip.w) discard;
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;

    SurfaceFrame at = sphereFrame(surface);
    mat3 frame = tangentFrame(surface, at.tangent);
    // Level 0 by hand: the map has no mips, and the derivatives of u jump
    // where it wraps.
    vec3 mapped = textureLod(u_normalMap, at.uv, 0.0).xyz;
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
    // By the footprint of a pixel either side of its centre where the cube
    // has levels (supersampled frames): its texels are point samples of the
    // scene themselves, and a pixel-wide filter of them still speckles. A
    // cube of one level reads level 0 as textureLod(.., 0) did.
    vec3 footprintX = 2.0 * dFdx(lookup), footprintY = 2.0 * dFdy(lookup);
    vec3 reflected = textureGrad(u_environment, lookup, footprintX, footprintY).rgb * u_mirror.params.x;

    // The seed's grey: grows with the angle between mapped and geometric normal.
    float departure = acos(clamp(dot(n, frame[2]), -1.0, 1.0)) / (0.5 * 3.14159265);
    float grey = clamp(u_mirror.params.y * departure, 0.0, 1.0);
    vec3 color = mix(reflected, vec3(0.18), grey);
    o_color = vec4(color, distance(world, u_view.eye.xyz));
}
