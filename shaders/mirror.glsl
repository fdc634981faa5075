// The mirror's parameters and its tangent frame, shared by the mirror pass
// and the crater stamp (which must agree on what "tangent space" means).

layout(std140, binding = UBO_MIRROR) uniform Mirror {
    mat4 model;        // object -> world
    mat4 normalModel;  // inverse-transpose of model
    vec4 centerRadius; // world centre of the capture, xyz; w bounding radius
    vec4 params;       // x reflectance, y tint, z reflection mode, w view mode
} u_mirror;

// Gram-Schmidt, so the interpolated tangent stays perpendicular to the
// interpolated normal; the handedness comes from the vertex.
mat3 tangentFrame(vec3 normal, vec4 tangent) {
    vec3 n = normalize(normal);
    vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
    vec3 b = tangent.w * cross(n, t);
    return mat3(t, b, n);
}
