#version 450 core
#include "common.glsl"
#include "lights.glsl"

in vec3 v_world;
in vec3 v_normal;
flat in vec3 v_origin;
flat in vec4 v_baseColor;
flat in vec4 v_checker;
flat in uint v_model;

layout(location = 0) out vec4 o_color;     // rgb linear; a unused
layout(location = 1) out float o_distance; // from the eye, for the capture's distance cube; no-op elsewhere

void main() {
    vec3 albedo = v_baseColor.rgb;
    float cell = v_checker.w;
    if (cell > 0.0) {
        vec2 k = floor((v_world.xz - v_origin.xz) / cell);
        if (mod(k.x + k.y, 2.0) != 0.0) albedo = v_checker.rgb;
    }
    vec3 color;
    if (v_model == MATERIAL_UNLIT) {
        // Exactly the scene's colour once the present pass encodes it again.
        color = albedo;
    } else {
        vec3 n = normalize(v_normal);
        // Two-sided materials are seen from behind too.
        if (!gl_FrontFacing) n = -n;
        color = lambert(albedo, n, v_world);
    }
    o_distance = distance(v_world, u_view.eye.xyz);
    o_color = vec4(color, 1.0);
}
