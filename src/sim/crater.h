#pragma once
// A crater to press into the mirror, in the mirror's object space so it stays
// on the mirror when the mirror moves. Made by picking (Space) or by a
// projectile's impact; consumed by render::CraterStamp.

#include <glm/glm.hpp>

namespace dimple {

// The crater a press makes unless a person asks for another, and the one a
// head-on shot at the reference speed makes: metres on the surface. Every
// command, the panel and the settings start from these.
inline constexpr float kDefaultCraterRadiusM = 0.15f;
inline constexpr float kDefaultCraterDepthM = 0.04f;

struct Crater {
    glm::vec3 center; // impact point on the surface, object space
    glm::vec3 normal; // outward surface normal there, object space, unit
    float radius;     // object-space units (the unit-sphere mirror: metres / ball radius)
    float depth;      // object-space units, > 0 presses inwards
    // Elongation for grazing hits: the crater is stretched by `stretch` (>= 1)
    // along `along` (unit, perpendicular to normal). stretch 1: circular.
    glm::vec3 along{1.0f, 0.0f, 0.0f};
    float stretch = 1.0f;
};

} // namespace dimple
