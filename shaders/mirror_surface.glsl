// The point of the mirror under a pixel and its normal through the normal
// map: what the shading passes (mirror.frag, mirror_corrected.frag) and the
// search pass (mirror_search.frag) all start from, so that they see the same
// surface; and the colour both shading passes give it.

layout(binding = TEX_NORMAL_MAP) uniform sampler2D u_normalMap;
layout(binding = TEX_ENVIRONMENT) uniform samplerCube u_environment;

struct MirrorPoint {
    vec3 incoming;  // unit view ray
    vec3 surface;   // relative to the centre
    vec3 world;
    vec4 clip;
    vec3 normal;    // through the normal map
    vec3 geometric; // the sphere's own
};

// False where the view ray through `onQuad` misses the sphere or meets it in
// front of the near plane. The caller discards those pixels before asking
// for the normal (mirrorNormal): llvmpipe skips the rest of a shader only
// for pixels already discarded, and a fifth of the quad lies off the sphere.
bool mirrorPoint(vec3 onQuad, out MirrorPoint m) {
    m.incoming = normalize(onQuad - u_view.eye.xyz);
    if (!spherePoint(m.incoming, m.surface)) return false;
    m.world = u_mirror.centerRadius.xyz + m.surface;
    m.clip = u_view.viewProj * vec4(m.world, 1.0);
    // In front of the near plane, as the clipper would have it.
    return m.clip.z >= -m.clip.w;
}

void mirrorNormal(inout MirrorPoint m) {
    SurfaceFrame at = sphereFrame(m.surface);
    mat3 frame = tangentFrame(m.surface, at.tangent);
    // Level 0 by hand: the map has no mips, and the derivatives of u jump
    // where it wraps.
    vec3 mapped = textureLod(u_normalMap, at.uv, 0.0).xyz;
    // A flat map's (0,0,1) gives back the geometric normal exactly.
    m.normal = normalize(frame * mapped);
    m.geometric = frame[2];
}

float mirrorDepth(MirrorPoint m) {
    return 0.5 * m.clip.z / m.clip.w + 0.5;
}

// The reflection seen in direction `lookup`, and the seed's grey, which
// grows with the angle between mapped and geometric normal. Alpha carries the
// distance from the eye.
vec4 mirrorColor(MirrorPoint m, vec3 lookup) {
    // By the footprint of a pixel either side of its centre where the cube
    // has levels (supersampled frames): its texels are point samples of the
    // scene themselves, and a pixel-wide filter of them still speckles. A
    // cube of one level reads level 0 as textureLod(.., 0) did.
    vec3 footprintX = 2.0 * dFdx(lookup), footprintY = 2.0 * dFdy(lookup);
    vec3 reflected = textureGrad(u_environment, lookup, footprintX, footprintY).rgb * u_mirror.params.x;
    float departure = acos(clamp(dot(m.normal, m.geometric), -1.0, 1.0)) / (0.5 * 3.14159265);
    float grey = clamp(u_mirror.params.y * departure, 0.0, 1.0);
    return vec4(mix(reflected, vec3(0.18), grey), distance(m.world, u_view.eye.xyz));
}
