// The corrected reflection lookup: a distance impostor (Szirmay-Kalos et al.
// 2005; GPU Gems 3, ch. 17). Instead of pretending the reflecting point sits
// at the capture centre, trace the reflected ray from the real point against
// the distances the capture stored, and look up the colour in the direction
// of the point where the ray meets them.
//
// The search runs over the angle phi between p (the surface point, relative
// to the centre) and the direction from the centre to a point of the ray:
// phi sweeps from 0 (at p) to theta, the angle between p and r (at
// infinity), so equal steps in phi are equal steps across the cube's texels
// however far the ray goes. In the plane of p and r, with a = (cos phi,
// sin phi), the ray point seen along a lies |p| sin(theta) / dot(a, w) from
// the centre, where dot(a, w) = sin(theta - phi). So
//     g = |p| sin(theta) - captured(a) * dot(a, w)
// turns positive exactly where that point lies at or beyond the captured
// surface. It is finite everywhere, and positive at phi = theta, so a
// crossing always exists; a linear search brackets the first one and a
// clamped secant refines it.
//
// Where the crossing is a jump in the captured distance (a near object's
// silhouette) rather than a surface, the ray either hit a side of that object
// the centre could not see, or passed behind it. Within THICKNESS of the near
// surface it counts as a hit; beyond, the search goes on, and if it never
// finds the far side the ray falls back to the last background it saw in
// front of the silhouette: never a black hole, never a NaN.
//
// Every tap is a plain cube lookup, so the search crosses face edges as the
// colour lookup does; nearest filtering needs no blending across them.
//
// Measured on llvmpipe (README, "Reflections: centre vs corrected"): 12 steps
// and 3 refinements are the fewest taps tried that meet the accuracy tests.
// The distances are nearest samples (bilinear ones blend a silhouette with
// the sky behind it into surfaces that are not there) of a separate R16F
// cube, a third cheaper to tap than an RGBA16F cube.

layout(binding = TEX_DISTANCE) uniform samplerCube u_distances;

const int SEARCH_STEPS = 12;
const int REFINE_STEPS = 3;
const int SEARCH_TAPS = SEARCH_STEPS + REFINE_STEPS;
// How far behind a near surface, relative to its distance, a ray still hits
// the object. Chosen on the accuracy scenes: 0.05 loses the sides of near
// boxes the centre cannot see, 0.3 the background just behind them.
const float THICKNESS = 0.2;

float capturedDistance(vec3 dir) {
    return textureLod(u_distances, dir, 0.0).r;
}

// The plane of p and r, and the quantities the search needs in it.
struct RayPlane {
    vec3 e1, e2; // e1 along p, e2 towards r
    vec2 w;      // dot(a, w) = sin(theta - phi)
    float k;     // |p| sin(theta)
};

vec3 inPlane(RayPlane s, vec2 a) {
    return a.x * s.e1 + a.y * s.e2;
}

// p: the surface point relative to the capture centre; r: unit reflected
// direction; taps: SEARCH_TAPS, or 0 where the answer is not wanted (the
// loop is the search's cost, and llvmpipe skips a loop no lane enters but
// not a branch some lane does not take).
vec3 correctedDirection(vec3 p, vec3 r, int taps) {
    float rho = length(p);
    vec3 e1 = p / rho;
    float cosTheta = dot(e1, r);
    float sinTheta = length(r - cosTheta * e1);
    // A radial ray stays in one direction: the bare lookup is exact.
    if (sinTheta < 1e-4) return r;
    RayPlane s = RayPlane(e1, (r - cosTheta * e1) / sinTheta, vec2(sinTheta, -cosTheta), rho * sinTheta);
    float dphi = atan(sinTheta, cosTheta) / float(SEARCH_STEPS);
    // Each step turns a by dphi: no trigonometry in the loop.
    vec2 turn = vec2(cos(dphi), sin(dphi));

    vec2 walk = vec2(1.0, 0.0), lo = walk, hi = vec2(cosTheta, sinTheta), before = lo, behind = hi;
    float gLo = s.k - capturedDistance(e1) * sinTheta, gHi = 1.0, gStep = gLo, dHi = SKY_DISTANCE;
    // Already at a surface at p: something touches the mirror there.
    if (gLo >= 0.0) return e1;
    int refined = -1; // < 0 while stepping, else refinement taps taken
    bool passed = false;
    // One flat loop, one tap per pass, stepping or refining. llvmpipe runs
    // every lane through every branch, and a refinement loop nested inside
    // the search loop cost ten times as much. A ray that passes behind an
    // object still gets all its steps, but no refining of a second crossing
    // (allowing for it cost 3% of the pass and changed no figure in the tests).
    for (int i = 0; i < taps; ++i) {
        bool stepping = refined < 0;
        walk = stepping ? vec2(walk.x * turn.x - walk.y * turn.y, walk.y * turn.x + walk.x * turn.y) : walk;
        // gLo < 0 <= gHi always, so the secant's division is safe.
        vec2 m = mix(lo, hi, clamp(gLo / (gLo - gHi), 0.1, 0.9));
        vec2 a = stepping ? walk : m * inversesqrt(dot(m, m));
        float d = capturedDistance(inPlane(s, a));
        float g = s.k - d * dot(a, s.w);
        bool beyond = g >= 0.0;
        // Only a change from in front to beyond starts a bracket: after
        // passing behind an object the search waits for the ray to come out.
        bool bracket = stepping && beyond && gStep < 0.0;
        // The sky needs no refining: it is as far as the bare direction.
        if (bracket && d > 0.5 * SKY_DISTANCE) return r;
        before = bracket ? lo : before;
        bool toHi = beyond && (bracket || !stepping);
        hi = toHi ? a : hi;
        gHi = toHi ? g : gHi;
        dHi = toHi ? d : dHi;
        lo = beyond ? lo : a;
        gLo = beyond ? gLo : g;
        gStep = stepping ? g : gStep;
        refined = bracket ? 0 : (stepping ? -1 : refined + 1);
        if (refined == REFINE_STEPS) {
            // The ray's distance at hi is k / dot(hi, w); compared without dividing.
            if (s.k < dHi * (1.0 + THICKNESS) * dot(hi, s.w)) return inPlane(s, hi);
            behind = passed ? behind : before;
            passed = true;
            refined = -1;
        }
    }
    // Out of taps: a crossing being refined is the best there is.
    return inPlane(s, refined >= 0 ? hi : behind);
}

// Searching at reduced rate. The search pass (mirror_search.frag) searches
// once per block of u_mirror.search.x pixels a side and keeps where along
// its ray it met the scene. The reflected image is smoother than the screen:
// where the four searches around a pixel met one surface at nearly one
// distance, the pixel's own ray meets it between them, so their distance,
// interpolated, taken along the pixel's own reflected ray, is the search's
// answer. Where they disagree (an object's outline, the sky beyond it, the
// mirror's own outline, where the blocks outside it were not searched) the
// pixel searches itself, so no edge is interpolated across.

layout(binding = TEX_MIRROR_SEARCH) uniform sampler2D u_searchHits;

// Farther along the ray than anything, so that p + t r is r's direction to
// float precision: the sky's hit, and that of a ray leaving radially.
const float FAR_HIT = 1e9;
// The relative spread of four neighbouring hits still taken as one smooth
// surface. Interpolating hits that differ by s misplaces the pixel's by
// about s^2 / 8 of its distance: at 0.05, 3e-4, a fifth of a texel of a
// 1024-texel face.
const float SMOOTH_SPREAD = 0.05;

// Where along the ray from p in direction r the direction `lookup` (from the
// centre) points: t with p + t r parallel to lookup.
float rayParameter(vec3 p, vec3 r, vec3 lookup) {
    vec3 rl = cross(r, lookup);
    float rl2 = dot(rl, rl);
    if (rl2 < 1e-12 * dot(lookup, lookup)) return FAR_HIT;
    return clamp(-dot(cross(p, lookup), rl) / rl2, 0.0, FAR_HIT);
}

vec3 shadedDirection(vec3 p, vec3 r) {
    float scale = u_mirror.search.x;
    vec2 at = gl_FragCoord.xy / scale - 0.5;
    ivec2 base = ivec2(floor(at));
    vec2 f = at - vec2(base);
    ivec2 last = textureSize(u_searchHits, 0) - 1;
    vec4 h = vec4(texelFetch(u_searchHits, clamp(base, ivec2(0), last), 0).r,
                  texelFetch(u_searchHits, clamp(base + ivec2(1, 0), ivec2(0), last), 0).r,
                  texelFetch(u_searchHits, clamp(base + ivec2(0, 1), ivec2(0), last), 0).r,
                  texelFetch(u_searchHits, clamp(base + ivec2(1, 1), ivec2(0), last), 0).r);
    float lo = min(min(h.x, h.y), min(h.z, h.w));
    float hi = max(max(h.x, h.y), max(h.z, h.w));
    // Outside the sphere the search target keeps its clear, -1.
    bool oneSurface = scale > 1.0 && lo >= 0.0 && hi <= lo * (1.0 + SMOOTH_SPREAD);
    float t = mix(mix(h.x, h.y, f.x), mix(h.z, h.w, f.x), f.y);
    vec3 searched = correctedDirection(p, r, oneSurface ? 0 : SEARCH_TAPS);
    return oneSurface ? p + t * r : searched;
}
