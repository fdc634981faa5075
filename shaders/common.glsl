// Declarations every pass shares. std140 layouts mirror render/uniforms.h.
#include "bindings.h"

layout(std140, binding = UBO_VIEW) uniform View {
    mat4 viewProj;
    mat4 invViewProj;
    mat4 view;
    vec4 eye; // xyz camera position
} u_view;

layout(std140, binding = UBO_SCENE) uniform SceneBlock {
    vec4 skyTop;    // sRGB
    vec4 skyBottom; // sRGB
    vec4 ambient;   // x: the ambient term
} u_scene;

vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

// For the passes that write display codes into a target that does not
// encode them itself (the supersampler's resolve into an RGBA8 target).
vec3 linearToSrgb(vec3 c) {
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

// Mixed in sRGB, as the scene format says, then taken to linear light.
vec3 skyRadiance(vec3 dir) {
    float t = clamp(0.5 * (normalize(dir).y + 1.0), 0.0, 1.0);
    return srgbToLinear(mix(u_scene.skyBottom.rgb, u_scene.skyTop.rgb, t));
}
