// The tangent frame a normal map is read in, shared by the mirror pass (which
// reads the map) and the crater stamp (which writes it): both must agree on
// what "tangent space" means. Both take the mesh's per-vertex frames: the
// stamp interpolates them across its triangles, the mirror evaluates the
// same frames exactly on the sphere (mirror.glsl); the two differ by far
// less than a crater's slopes. glTF normal textures (model.frag) are read
// in the same frame, from the file's tangents.

// Gram-Schmidt, so the interpolated tangent stays perpendicular to the
// interpolated normal; the handedness comes from the vertex.
mat3 tangentFrame(vec3 normal, vec4 tangent) {
    vec3 n = normalize(normal);
    vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
    vec3 b = tangent.w * cross(n, t);
    return mat3(t, b, n);
}
