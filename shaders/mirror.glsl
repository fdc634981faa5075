// The mirror's parameters and its tangent frame.
#include "tangent_frame.glsl"

layout(std140, binding = UBO_MIRROR) uniform Mirror {
    mat4 model;        // object -> world
    vec4 centerRadius; // world centre of the capture, xyz; w bounding radius
    vec4 params;       // x reflectance, y tint, z reflection mode, w view mode
} u_mirror;
