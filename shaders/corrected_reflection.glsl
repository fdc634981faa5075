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

// p: the surface point relative to the capture centre; r: unit reflected direction.
vec3 correctedDirection(vec3 p, vec3 r) {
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
    for (int i = 0; i < SEARCH_STEPS + REFINE_STEPS; ++i) {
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
