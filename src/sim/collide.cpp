#include "sim/collide.h"

#include <cmath>

namespace dimple {

std::optional<SegmentHit> segmentHitsSphere(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, float radius) {
    const glm::vec3 d = p1 - p0, m = p0 - center;
    const float c = glm::dot(m, m) - radius * radius;
    if (c <= 0.0f) return SegmentHit{0.0f, glm::dot(m, m) > 0.0f ? glm::normalize(m) : glm::vec3(0, 1, 0)};
    const float a = glm::dot(d, d), b = glm::dot(m, d);
    if (b >= 0.0f || a == 0.0f) return std::nullopt; // outside and not approaching
    const float disc = b * b - a * c;
    if (disc < 0.0f) return std::nullopt;
    const float t = (-b - std::sqrt(disc)) / a;
    if (t > 1.0f) return std::nullopt;
    return SegmentHit{t, glm::normalize(m + t * d)};
}

std::optional<SegmentHit> segmentHitsBox(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, glm::vec3 size) {
    const glm::vec3 half = 0.5f * size, local = p0 - center, d = p1 - p0;
    float tNear = 0.0f, tFar = 1.0f;
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0f) {
            if (std::abs(local[i]) > half[i]) return std::nullopt;
            continue;
        }
        float t0 = (-half[i] - local[i]) / d[i], t1 = (half[i] - local[i]) / d[i];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) tNear = t0, axis = i;
        tFar = std::min(tFar, t1);
        if (tNear > tFar) return std::nullopt;
    }
    glm::vec3 normal(0.0f);
    if (axis >= 0) {
        normal[axis] = d[axis] > 0.0f ? -1.0f : 1.0f;
    } else {
        // Started inside: leave through the nearest face.
        const glm::vec3 gap = half - glm::abs(local);
        axis = gap.x <= gap.y && gap.x <= gap.z ? 0 : (gap.y <= gap.z ? 1 : 2);
        normal[axis] = local[axis] < 0.0f ? -1.0f : 1.0f;
    }
    return SegmentHit{tNear, normal};
}

std::optional<SegmentHit> segmentHitsRectangle(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, glm::vec2 extents) {
    const float y0 = p0.y - center.y, y1 = p1.y - center.y;
    if ((y0 > 0.0f && y1 > 0.0f) || (y0 < 0.0f && y1 < 0.0f) || y0 == y1) return std::nullopt;
    const float t = y0 / (y0 - y1);
    const glm::vec3 p = p0 + t * (p1 - p0);
    if (std::abs(p.x - center.x) > 0.5f * extents.x || std::abs(p.z - center.z) > 0.5f * extents.y) return std::nullopt;
    return SegmentHit{t, glm::vec3(0.0f, y0 >= 0.0f ? 1.0f : -1.0f, 0.0f)};
}

std::optional<SegmentHit> segmentHitsObject(glm::vec3 p0, glm::vec3 p1, const Object& object, glm::vec3 center) {
    switch (object.shape) {
    case Shape::Plane: return segmentHitsRectangle(p0, p1, center, {object.size.x, object.size.z});
    case Shape::Box: return segmentHitsBox(p0, p1, center, object.size);
    case Shape::Sphere: return segmentHitsSphere(p0, p1, center, object.radius);
    case Shape::Model: return std::nullopt;
    }
    return std::nullopt;
}

bool segmentNearSphere(glm::vec3 p0, glm::vec3 p1, glm::vec3 center, float radius) {
    const glm::vec3 d = p1 - p0;
    const float len2 = glm::dot(d, d);
    const float t = len2 > 0.0f ? glm::clamp(glm::dot(center - p0, d) / len2, 0.0f, 1.0f) : 0.0f;
    const glm::vec3 gap = p0 + t * d - center;
    return glm::dot(gap, gap) <= radius * radius;
}

} // namespace dimple
