// One crater being pressed, and its height profile: the GLSL twin of
// src/sim/crater_profile.h (the reasons for the shape are there).

layout(std140, binding = UBO_STAMP) uniform Stamp {
    vec4 centerRadius; // object-space centre, xyz; w radius
    vec4 alongStretch; // unit elongation axis, xyz; w stretch (1: round)
    vec4 depthSource;  // x depth (> 0 presses in); yz scratch texel minus map texel
} u_stamp;

float craterHeight(float d, float radius, float depth) {
    float s = min(d * d / (radius * radius), 1.0);
    float k = 1.0 - s;
    return depth * k * k * k * (5.0 * s - 1.0);
}

float craterSlope(float d, float radius, float depth) {
    float s = min(d * d / (radius * radius), 1.0);
    float k = 1.0 - s;
    return depth * k * k * (8.0 - 20.0 * s) * (2.0 * d / (radius * radius));
}

// The elongation undone: its length is where the profile is read.
vec3 craterOffset(vec3 p) {
    vec3 offset = p - u_stamp.centerRadius.xyz;
    vec3 along = u_stamp.alongStretch.xyz;
    return offset + (1.0 / u_stamp.alongStretch.w - 1.0) * along * dot(offset, along);
}
