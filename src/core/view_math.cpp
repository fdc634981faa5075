#include "core/view_math.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace dimple {

glm::vec3 upFor(glm::vec3 forward) {
    const glm::vec3 f = glm::normalize(forward);
    if (std::abs(f.y) > 0.999f) return f.y < 0.0f ? glm::vec3(0, 0, -1) : glm::vec3(0, 0, 1);
    return {0, 1, 0};
}

glm::mat4 lookAlong(glm::vec3 eye, glm::vec3 forward) { return glm::lookAt(eye, eye + forward, upFor(forward)); }

glm::mat4 perspectiveInfinite(float fovYRad, float aspect, float zNear) {
    return glm::infinitePerspective(fovYRad, aspect, zNear);
}

const std::array<CubeFace, 6>& cubeFaces() {
    static const std::array<CubeFace, 6> faces{{
        {{1, 0, 0}, {0, -1, 0}},
        {{-1, 0, 0}, {0, -1, 0}},
        {{0, 1, 0}, {0, 0, 1}},
        {{0, -1, 0}, {0, 0, -1}},
        {{0, 0, 1}, {0, -1, 0}},
        {{0, 0, -1}, {0, -1, 0}},
    }};
    return faces;
}

glm::mat4 cubeFaceView(glm::vec3 center, int face) {
    const CubeFace& f = cubeFaces()[static_cast<std::size_t>(face)];
    return glm::lookAt(center, center + f.forward, f.up);
}

glm::mat4 cubeFaceProjection(float zNear) { return perspectiveInfinite(glm::radians(90.0f), 1.0f, zNear); }

CubeTexel cubeLookup(glm::vec3 d) {
    const glm::vec3 a = glm::abs(d);
    int face;
    float sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0 ? 0 : 1;
        ma = a.x;
        sc = d.x >= 0 ? -d.z : d.z;
        tc = -d.y;
    } else if (a.y >= a.z) {
        face = d.y >= 0 ? 2 : 3;
        ma = a.y;
        sc = d.x;
        tc = d.y >= 0 ? d.z : -d.z;
    } else {
        face = d.z >= 0 ? 4 : 5;
        ma = a.z;
        sc = d.z >= 0 ? d.x : -d.x;
        tc = -d.y;
    }
    return {face, {0.5f * (sc / ma + 1.0f), 0.5f * (tc / ma + 1.0f)}};
}

Frustum frustumOf(const glm::mat4& m) {
    // Gribb & Hartmann: rows of the matrix combine into the clip planes.
    const glm::mat4 t = glm::transpose(m);
    Frustum f;
    f.planes = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[3] + t[2], t[3] - t[2]};
    for (glm::vec4& p : f.planes) {
        const float len = glm::length(glm::vec3(p));
        if (len > 0.0f) p /= len;
    }
    return f;
}

bool intersects(const Frustum& frustum, const Sphere& sphere) {
    for (const glm::vec4& p : frustum.planes) {
        // The infinite far plane comes out as (0,0,0,w): no normal, never culls.
        if (glm::dot(glm::vec3(p), glm::vec3(p)) == 0.0f) continue;
        if (glm::dot(glm::vec3(p), sphere.center) + p.w < -sphere.radius) return false;
    }
    return true;
}

} // namespace dimple
