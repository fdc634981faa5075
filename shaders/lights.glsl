// The frame's lights (render/uniforms.h) and the shading models that read
// them. Every model asks lightSample() what each light gives the point it
// shades, so a new kind of light is added once, here, for all of them; the
// glTF metallic-roughness BRDF sits beside lambert(), under the same lights.

struct Light {
    vec4 toLight; // xyz unit vector towards a directional light
    vec4 color;   // linear rgb
};

layout(std430, binding = SSBO_LIGHTS) readonly buffer Lights {
    uvec4 count; // x entries
    Light entries[];
} b_lights;

// What one light brings to a point: the unit vector towards it, and the
// light arriving there, in the scene's units (scene/scene.h: a white Lambert
// surface square on to it shows `radiance`).
struct LightSample {
    vec3 toLight;
    vec3 radiance;
};

uint lightCount() { return b_lights.count.x; }

LightSample lightSample(uint i, vec3 world) {
    return LightSample(b_lights.entries[i].toLight.xyz, b_lights.entries[i].color.rgb);
}

// Diffuse under every light, plus the scene's ambient term.
vec3 lambert(vec3 albedo, vec3 n, vec3 world) {
    vec3 light = vec3(u_scene.ambient.x);
    for (uint i = 0u; i < lightCount(); ++i) {
        LightSample s = lightSample(i, world);
        light += s.radiance * max(dot(n, s.toLight), 0.0);
    }
    return albedo * light;
}
