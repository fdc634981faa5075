// The mirror's parameters and its tangent frame.
#include "tangent_frame.glsl"

layout(std140, binding = UBO_MIRROR) uniform Mirror {
    mat4 model;        // object -> world
    vec4 centerRadius; // world centre of the capture and the sphere, xyz; w the sphere's radius
    vec4 params;       // x reflectance, y tint, z reflection mode, w view mode
    vec4 search;       // x pixels a side of the corrected search's blocks; 1: every pixel searches
} u_mirror;

// Where the view ray first meets the sphere, relative to its centre; false
// where it misses.
bool spherePoint(vec3 incoming, out vec3 surface) {
    vec3 oc = u_view.eye.xyz - u_mirror.centerRadius.xyz;
    float r = u_mirror.centerRadius.w;
    float b = dot(oc, incoming);
    // r^2 - (distance from the centre to the ray)^2, rather than b^2 - c,
    // which cancels away the outline's precision when the eye is far.
    vec3 closest = oc - b * incoming;
    float disc = r * r - dot(closest, closest);
    surface = oc + (-b - sqrt(max(disc, 0.0))) * incoming;
    return disc >= 0.0;
}

struct SurfaceFrame {
    vec2 uv;
    vec4 tangent; // xyz world, w handedness
};

// The UV layout and tangents of makeUvSphere (scene/mesh.cpp), evaluated
// exactly at a point of the sphere: world offset from the centre.
SurfaceFrame sphereFrame(vec3 surface) {
    // model is a rotation times a uniform scale, so its transpose undoes the
    // rotation up to that scale.
    mat3 toWorld = mat3(u_mirror.model);
    vec3 n = normalize(transpose(toWorld) * surface);
    float cosLat = length(n.xz);
    vec2 uv = vec2(fract(atan(-n.x, -n.z) / (2.0 * 3.14159265)), atan(n.y, cosLat) / 3.14159265 + 0.5);
    // d(position)/d(lon) without its cos(lat) factor, as the mesh stores it;
    // at the poles themselves any horizontal direction is as good.
    vec3 east = cosLat > 1e-6 ? vec3(n.z, 0.0, -n.x) / cosLat : vec3(-1.0, 0.0, 0.0);
    return SurfaceFrame(uv, vec4(toWorld * east, 1.0));
}
