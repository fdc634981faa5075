// The frame's lights (render/uniforms.h) and the shading models that read
// them. The glTF metallic-roughness BRDF will sit beside lambert(), under
// the same lights.

struct Light {
    vec4 toLight; // xyz unit vector towards a directional light
    vec4 color;   // linear rgb
};

layout(std430, binding = SSBO_LIGHTS) readonly buffer Lights {
    uvec4 count; // x entries
    Light entries[];
} b_lights;

// Diffuse under every light, plus the scene's ambient term.
vec3 lambert(vec3 albedo, vec3 n) {
    vec3 light = vec3(u_scene.ambient.x);
    for (uint i = 0u; i < b_lights.count.x; ++i)
        light += b_lights.entries[i].color.rgb * max(dot(n, b_lights.entries[i].toLight.xyz), 0.0);
    return albedo * light;
}
