#version 450 core
#include "common.glsl"

in vec3 v_world;
in vec3 v_normal;
flat in vec4 v_center;
flat in vec4 v_color;
flat in vec4 v_checker;
flat in float v_unlit;

layout(location = 0) out vec4 o_color;     // rgb linear; a unused
layout(location = 1) out float o_distance; // from the eye, for the capture's distance cube; no-op elsewhere

void main() {
    vec3 albedo = v_color.rgb;
    float cell = v_center.w;
    if (cell > 0.0) {
        vec2 k = floor((v_world.xz - v_center.xz) / cell);
        if (mod(k.x + k.y, 2.0) != 0.0) albedo = v_checker.rgb;
    }
    vec3 color;
    if (v_unlit > 0.5) {
        // Exactly the scene's colour once the present pass encodes it again.
        color = albedo;
    } else {
        vec3 n = normalize(v_normal);
        // Two-sided: planes are seen from below too.
        if (!gl_FrontFacing) n = -n;
        float diffuse = max(dot(n, u_scene.toLight.xyz), 0.0);
        color = albedo * (u_scene.lightColor.w + u_scene.lightColor.rgb * diffuse);
    }
    o_distance = distance(v_world, u_view.eye.xyz);
    o_color = vec4(color, 1.0);
}
