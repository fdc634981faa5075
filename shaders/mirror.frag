#version 450 core
#include "common.glsl"
#include "mirror.glsl"

layout(binding = TEX_ENVIRONMENT) uniform samplerCube u_environment;
layout(binding = TEX_NORMAL_MAP) uniform sampler2D u_normalMap;

in vec3 v_world;
in vec3 v_normal;
in vec4 v_tangent;
in vec2 v_uv;

layout(location = 0) out vec4 o_color;

// Linear-search steps and secant refinements of the corrected lookup. The
// search runs in t, with distance along the ray s = radius * t / (1 - t), so
// t = 1 is infinitely far and a crossing always exists in [0, 1].
const int SEARCH_STEPS = 14;
const int SECANT_STEPS = 4;

// Positive once the ray point q (relative to the capture centre) lies at or
// beyond the surface the centre saw in q's direction. Inverse distances keep
// the whole infinite ray finite: the sky's 1/distance is almost zero.
float beyondSurface(vec3 q) {
    float captured = textureLod(u_environment, q, 0.0).a;
    return 1.0 / captured - 1.0 / max(length(q), 1e-6);
}

// Distance-impostor lookup (Szirmay-Kalos et al. 2005; GPU Gems 3, ch. 17):
// trace the reflected ray from the real surface point against the depth the
// capture stored, instead of pretending the point sits at the centre.
vec3 correctedDirection(vec3 origin, vec3 dir) {
    float scale = u_mirror.centerRadius.w;
    float tPrev = 0.0;
    float hPrev = beyondSurface(origin);
    for (int i = 1; i <= SEARCH_STEPS; ++i) {
        float t = float(i) / float(SEARCH_STEPS);
        // t = 1 itself would divide by zero; its point is the bare direction.
        vec3 q = (i == SEARCH_STEPS) ? dir * 1e6 : origin + dir * (scale * t / (1.0 - t));
        float h = beyondSurface(q);
        if (h >= 0.0) {
            float lo = tPrev, hi = t, hLo = hPrev, hHi = h;
            for (int k = 0; k < SECANT_STEPS; ++k) {
                float tm = mix(lo, hi, clamp(hLo / (hLo - hHi), 0.05, 0.95));
                float hm = beyondSurface(origin + dir * (scale * tm / (1.0 - tm)));
                if (hm >= 0.0) { hi = tm; hHi = hm; } else { lo = tm; hLo = hm; }
            }
            float tHit = mix(lo, hi, clamp(hLo / (hLo - hHi), 0.0, 1.0));
            return tHit >= 0.999 ? dir : origin + dir * (scale * tHit / (1.0 - tHit));
        }
        tPrev = t;
        hPrev = h;
    }
    return dir;
}

void main() {
    mat3 frame = tangentFrame(v_normal, v_tangent);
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

    vec3 incoming = normalize(v_world - u_view.eye.xyz);
    vec3 r = reflect(incoming, n);
    vec3 lookup = r;
    if (int(u_mirror.params.z) == REFLECT_CORRECTED)
        lookup = correctedDirection(v_world - u_mirror.centerRadius.xyz, r);
    vec3 reflected = textureLod(u_environment, lookup, 0.0).rgb * u_mirror.params.x;

    // The seed's grey: grows with the angle between mapped and geometric normal.
    float departure = acos(clamp(dot(n, frame[2]), -1.0, 1.0)) / (0.5 * 3.14159265);
    float grey = clamp(u_mirror.params.y * departure, 0.0, 1.0);
    vec3 color = mix(reflected, vec3(0.18), grey);
    o_color = vec4(color, distance(v_world, u_view.eye.xyz));
}
