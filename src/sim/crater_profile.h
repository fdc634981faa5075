#pragma once
// The crater's shape: a height field over the surface, in object units, as a
// function of distance from the crater's centre. shaders/crater.glsl is its
// GLSL twin; crater_stamp_gltest holds the stamped texels to this one.
//
// With s = (d / radius)^2 the profile is
//     h(s) = depth * (1 - s)^3 * (5 s - 1)   for s < 1, else 0.
// A bowl of depth `depth` at the centre, crossing zero at d = 0.447 r and
// rising to a rim of 0.216 depth at d = 0.632 r. The factor (5 s - 1) is what
// balances the volume: the integral of h over the disc is exactly zero, so the
// rim holds what the bowl pushed out. (1 - s)^3 makes h, its slope and its
// curvature vanish at the edge, so the normals meet the untouched surface
// without a kink a mirror would show; h is a polynomial in d^2, so the bottom
// is smooth too.

#include "sim/crater.h"

#include <algorithm>

namespace dimple {

inline float craterHeight(float distance, float radius, float depth) {
    const float s = std::min(distance * distance / (radius * radius), 1.0f);
    const float k = 1.0f - s;
    return depth * k * k * k * (5.0f * s - 1.0f);
}

// dh/dd: positive inside the bowl (the surface climbs outwards), negative
// on the rim's outer flank.
inline float craterSlope(float distance, float radius, float depth) {
    const float s = std::min(distance * distance / (radius * radius), 1.0f);
    const float k = 1.0f - s;
    return depth * k * k * (8.0f - 20.0f * s) * (2.0f * distance / (radius * radius));
}

// The offset from the crater's centre with the elongation undone: its
// length is the distance the profile is evaluated at. Chord distance in
// object space, so it means the same on any part of any mesh: at a pole, on
// the equator, across the texture's seam.
inline glm::vec3 craterOffset(const Crater& crater, glm::vec3 p) {
    const glm::vec3 offset = p - crater.center;
    return offset + (1.0f / crater.stretch - 1.0f) * crater.along * glm::dot(offset, crater.along);
}

// The farthest (chord) distance from the centre at which the crater changes anything.
inline float craterReach(const Crater& crater) { return crater.radius * crater.stretch; }

} // namespace dimple
