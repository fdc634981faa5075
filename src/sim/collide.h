#pragma once
// Analytic segment tests against the scene's simple shapes, for projectiles
// that stop on the floor and on objects. A segment runs p0 -> p1, with
// t in [0, 1]; the shapes are axis-aligned, as the scene draws them.

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <optional>

namespace dimple {

struct SegmentHit {
    float t;          // along p0 -> p1, in [0, 1]
    glm::vec3 normal; // unit, facing the side the segment came from
};

// A segment that starts inside a box or sphere hits at t = 0, so an object
// that moves onto a projectile stops it rather than letting it out.
std::optional<SegmentHit> segmentHitsSphere(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, float radius);
std::optional<SegmentHit> segmentHitsBox(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, glm::vec3 size);
// A horizontal rectangle at center.y, extents x by z; hit from either side.
std::optional<SegmentHit> segmentHitsRectangle(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, glm::vec2 extents);

// The object's shape, centred at `center` (its place at the moment tested).
std::optional<SegmentHit> segmentHitsObject(glm::vec3 p0, glm::vec3 p1, const Object& object, glm::vec3 center);

// Whether any point of the segment lies within `radius` of `center`: the
// cheap test that spares a miss the exact one.
bool segmentNearSphere(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, float radius);

} // namespace dimple
