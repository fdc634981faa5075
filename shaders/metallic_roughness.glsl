// The glTF 2.0 metallic-roughness BRDF (the specification's Appendix B):
// Lambert diffuse (albedo / pi) and GGX specular with the height-correlated
// Smith visibility, mixed by Schlick's Fresnel, metals tinting the
// reflection. Needs lights.glsl.
//
// The scene's lights are in its own units (scene/scene.h), where a white
// Lambert surface square on to radiance c shows c: the BRDF is multiplied by
// pi, so a white rough dielectric comes out as lambert() does, less what the
// Fresnel term sends into the specular lobe.

const float kPi = 3.14159265358979;

struct SurfacePoint {
    vec3 world;
    vec3 n;        // unit, facing the viewer's side
    vec3 toEye;    // unit
    vec3 baseColor; // linear
    float metallic;
    float roughness; // perceptual; alpha = roughness^2
    float occlusion; // of the ambient light only, as the specification says
    vec3 emissive;
};

vec3 fresnelSchlick(vec3 f0, float vDotH) {
    return f0 + (1.0 - f0) * pow(1.0 - clamp(vDotH, 0.0, 1.0), 5.0);
}

float ggxDistribution(float alpha, float nDotH) {
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// V = G / (4 |n.l| |n.v|), Smith's height-correlated form.
float smithVisibility(float alpha, float nDotL, float nDotV) {
    float a2 = alpha * alpha;
    float gv = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
    float gl = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
    float sum = gv + gl;
    return sum > 0.0 ? 0.5 / sum : 0.0;
}

// The light that arrives from all around: today the scene's ambient term on
// the diffuse colour. Image-based lighting replaces this one function, with
// the specular part it leaves out.
vec3 environmentLight(SurfacePoint p, vec3 diffuseColor) {
    return u_scene.ambient.x * diffuseColor * p.occlusion;
}

vec3 metallicRoughness(SurfacePoint p) {
    vec3 diffuseColor = mix(p.baseColor, vec3(0.0), p.metallic);
    vec3 f0 = mix(vec3(0.04), p.baseColor, p.metallic);
    // Perfectly smooth GGX is a delta no light sample can hit; clamping keeps highlights finite.
    float alpha = max(p.roughness * p.roughness, 1e-3);
    float nDotV = max(dot(p.n, p.toEye), 1e-4);
    vec3 color = environmentLight(p, diffuseColor) + p.emissive;
    for (uint i = 0u; i < lightCount(); ++i) {
        LightSample s = lightSample(i, p.world);
        float nDotL = dot(p.n, s.toLight);
        if (nDotL <= 0.0) continue;
        vec3 h = normalize(s.toLight + p.toEye);
        vec3 f = fresnelSchlick(f0, dot(p.toEye, h));
        vec3 diffuse = (1.0 - f) * diffuseColor / kPi;
        vec3 specular = f * ggxDistribution(alpha, max(dot(p.n, h), 0.0)) * smithVisibility(alpha, nDotL, nDotV);
        color += kPi * (diffuse + specular) * s.radiance * nDotL;
    }
    return color;
}
