// The frame's lights (render/uniforms.h) and the shading models that read
// them. Every model asks lightSample() what each light gives the point it
// shades, so a new kind of light is added once, here, for all of them; the
// glTF metallic-roughness BRDF sits beside lambert(), under the same lights.

struct Light {
    vec4 toLight;  // directional and spot: xyz unit vector against the light's travel
    vec4 color;    // linear rgb, times the intensity
    vec4 position; // point and spot: xyz; w the range, 0 for no range window
    vec4 cone;     // spot: x, y take the cosine off the axis to 0 at the outer cone, 1 at the inner
    uvec4 params;  // x: LIGHT_*
};

layout(std140, binding = UBO_LIGHTS) uniform Lights {
    uvec4 count; // x entries
    Light entries[MAX_LIGHTS];
} u_lights;

// What one light brings to a point: the unit vector towards it, and the
// light arriving there, in the scene's units (scene/scene.h: a white Lambert
// surface square on to it shows `radiance`).
struct LightSample {
    vec3 toLight;
    vec3 radiance;
};

uint lightCount() { return u_lights.count.x; }

// KHR_lights_punctual's window: the inverse square law's light brought
// smoothly to nothing at the range, rather than cut off there.
float rangeWindow(float d, float range) {
    if (range <= 0.0) return 1.0;
    float r = d / range;
    return clamp(1.0 - (r * r) * (r * r), 0.0, 1.0);
}

LightSample lightSample(uint i, vec3 world) {
    Light light = u_lights.entries[i];
    if (light.params.x == LIGHT_DIRECTIONAL) return LightSample(light.toLight.xyz, light.color.rgb);
    vec3 offset = light.position.xyz - world;
    // A point on the light itself would divide by zero: light it as one a
    // hundredth of a millimetre away.
    float d2 = max(dot(offset, offset), 1e-10);
    float d = sqrt(d2);
    vec3 toLight = offset / d;
    float falloff = rangeWindow(d, light.position.w) / d2;
    if (light.params.x == LIGHT_SPOT) {
        float cone = clamp(dot(light.toLight.xyz, toLight) * light.cone.x + light.cone.y, 0.0, 1.0);
        falloff *= cone * cone;
    }
    return LightSample(toLight, light.color.rgb * falloff);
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
