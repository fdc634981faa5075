// The point of the mirror under a pixel and its normal through the normal
// map: what the shading pass and the search pass (mirror_search.frag) both
// start from, so that the two see the same surface.

layout(binding = TEX_NORMAL_MAP) uniform sampler2D u_normalMap;

struct MirrorPoint {
    vec3 incoming;  // unit view ray
    vec3 surface;   // relative to the centre
    vec3 world;
    vec4 clip;
    vec3 normal;    // through the normal map
    vec3 geometric; // the sphere's own
};

// False where the view ray through `onQuad` misses the sphere or meets it in
// front of the near plane.
bool mirrorPoint(vec3 onQuad, out MirrorPoint m) {
    m.incoming = normalize(onQuad - u_view.eye.xyz);
    if (!spherePoint(m.incoming, m.surface)) return false;
    m.world = u_mirror.centerRadius.xyz + m.surface;
    m.clip = u_view.viewProj * vec4(m.world, 1.0);
    // In front of the near plane, as the clipper would have it.
    if (m.clip.z < -m.clip.w) return false;

    SurfaceFrame at = sphereFrame(m.surface);
    mat3 frame = tangentFrame(m.surface, at.tangent);
    // Level 0 by hand: the map has no mips, and the derivatives of u jump
    // where it wraps.
    vec3 mapped = textureLod(u_normalMap, at.uv, 0.0).xyz;
    // A flat map's (0,0,1) gives back the geometric normal exactly.
    m.normal = normalize(frame * mapped);
    m.geometric = frame[2];
    return true;
}
