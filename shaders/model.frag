#version 450 core
// A glTF primitive's pixel: its material's factors, textures and vertex
// colour, shaded unlit or by the metallic-roughness BRDF.
#include "common.glsl"
#include "lights.glsl"
#include "metallic_roughness.glsl"
#include "object_storage.glsl"
#include "tangent_frame.glsl"

in vec3 v_world;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv0;
in vec2 v_uv1;
in vec4 v_color;
flat in uint v_material;

layout(binding = TEX_MATERIAL + TEXTURE_BASE_COLOR) uniform sampler2D t_baseColor;         // sRGB
layout(binding = TEX_MATERIAL + TEXTURE_METALLIC_ROUGHNESS) uniform sampler2D t_metalRough; // G roughness, B metal
layout(binding = TEX_MATERIAL + TEXTURE_NORMAL) uniform sampler2D t_normal;
layout(binding = TEX_MATERIAL + TEXTURE_OCCLUSION) uniform sampler2D t_occlusion; // R
layout(binding = TEX_MATERIAL + TEXTURE_EMISSIVE) uniform sampler2D t_emissive;   // sRGB

layout(location = 0) out vec4 o_color;     // rgb linear, a coverage for ALPHA_BLEND
layout(location = 1) out float o_distance; // from the eye, for the capture's distance cube

// What every pixel reads of its material, loaded field by field: a copy
// of the whole Material would load its texture transforms too, which
// llvmpipe pays for at every pixel, textured or not.
struct MaterialFactors {
    vec4 baseColor;
    uvec4 params;
    vec4 surface;
    vec4 emissive;
};

MaterialFactors factorsOf(uint material) {
    return MaterialFactors(b_materials[material].baseColor, b_materials[material].params,
                           b_materials[material].surface, b_materials[material].emissive);
}

bool hasTexture(MaterialFactors m, int texture) { return (m.params.y & (1u << uint(texture))) != 0u; }

// Screen-space derivatives, taken at the top of main() before any branch:
// inside one they are undefined, and where a 2x2 quad straddles a
// triangle's edge llvmpipe then picks a far too coarse mip level, a line
// of the texture's average colour along the edge.
struct Derivatives {
    vec3 worldDx, worldDy;
    vec2 uv0Dx, uv0Dy, uv1Dx, uv1Dy;
};

// Where a material samples one of its textures, with the derivatives the
// mip level comes from, both through KHR_texture_transform.
struct TexCoord {
    vec2 uv, dx, dy;
};

TexCoord texCoordOf(uint material, int texture, Derivatives d) {
    vec4 row0 = b_materials[material].uvTransform[2 * texture];
    vec4 row1 = b_materials[material].uvTransform[2 * texture + 1];
    bool second = row0.w == 1.0;
    vec3 uv = vec3(second ? v_uv1 : v_uv0, 1.0);
    vec2 dx = second ? d.uv1Dx : d.uv0Dx, dy = second ? d.uv1Dy : d.uv0Dy;
    return TexCoord(vec2(dot(row0.xyz, uv), dot(row1.xyz, uv)), vec2(dot(row0.xy, dx), dot(row1.xy, dx)),
                    vec2(dot(row0.xy, dy), dot(row1.xy, dy)));
}

vec4 sampleAt(sampler2D image, TexCoord at) { return textureGrad(image, at.uv, at.dx, at.dy); }

// The frame a normal texture is read in: the file's tangents, else one
// from the screen-space derivatives of position and texture coordinates.
mat3 normalFrame(vec3 n, TexCoord at, Derivatives d) {
    if (v_tangent.w != 0.0) return tangentFrame(n, vec4(v_tangent.xyz, sign(v_tangent.w)));
    vec3 dp1 = d.worldDx, dp2 = d.worldDy;
    vec2 duv1 = at.dx, duv2 = at.dy;
    vec3 dp2perp = cross(dp2, n), dp1perp = cross(n, dp1);
    vec3 t = dp2perp * duv1.x + dp1perp * duv2.x;
    vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;
    float scale = inversesqrt(max(max(dot(t, t), dot(b, b)), 1e-20));
    return mat3(t * scale, b * scale, n);
}

void main() {
    Derivatives d = Derivatives(dFdx(v_world), dFdy(v_world), dFdx(v_uv0), dFdy(v_uv0), dFdx(v_uv1), dFdy(v_uv1));
    MaterialFactors m = factorsOf(v_material);
    vec4 base = m.baseColor * v_color;
    if (hasTexture(m, TEXTURE_BASE_COLOR)) base *= sampleAt(t_baseColor, texCoordOf(v_material, TEXTURE_BASE_COLOR, d));
    if (m.params.z == ALPHA_MASK && base.a < m.surface.z) discard;
    // Coverage only where it blends: elsewhere the file's alpha means nothing.
    float alpha = m.params.z == ALPHA_BLEND ? base.a : 1.0;
    o_distance = distance(v_world, u_view.eye.xyz);
    if (m.params.x == MATERIAL_UNLIT) {
        o_color = vec4(base.rgb, alpha);
        return;
    }
    SurfacePoint p;
    p.world = v_world;
    p.toEye = normalize(u_view.eye.xyz - v_world);
    p.baseColor = base.rgb;
    p.metallic = m.surface.x;
    p.roughness = m.surface.y;
    if (hasTexture(m, TEXTURE_METALLIC_ROUGHNESS)) {
        vec4 mr = sampleAt(t_metalRough, texCoordOf(v_material, TEXTURE_METALLIC_ROUGHNESS, d));
        p.roughness *= mr.g;
        p.metallic *= mr.b;
    }
    p.metallic = clamp(p.metallic, 0.0, 1.0);
    p.roughness = clamp(p.roughness, 0.0, 1.0);
    // Double-sided materials are seen from behind too, the whole frame
    // turned round to face the viewer.
    float facing = gl_FrontFacing ? 1.0 : -1.0;
    vec3 n = normalize(v_normal);
    if (hasTexture(m, TEXTURE_NORMAL)) {
        TexCoord at = texCoordOf(v_material, TEXTURE_NORMAL, d);
        vec3 tn = sampleAt(t_normal, at).xyz * 2.0 - 1.0;
        tn.xy *= m.surface.w;
        n = normalize(normalFrame(n, at, d) * tn);
    }
    p.n = facing * n;
    p.occlusion = 1.0;
    if (hasTexture(m, TEXTURE_OCCLUSION))
        p.occlusion =
            1.0 + m.emissive.w * (sampleAt(t_occlusion, texCoordOf(v_material, TEXTURE_OCCLUSION, d)).r - 1.0);
    // The factor applies with or without a texture; black unless the file says otherwise.
    p.emissive = m.emissive.rgb;
    if (hasTexture(m, TEXTURE_EMISSIVE))
        p.emissive *= sampleAt(t_emissive, texCoordOf(v_material, TEXTURE_EMISSIVE, d)).rgb;
    o_color = vec4(metallicRoughness(p), alpha);
}
