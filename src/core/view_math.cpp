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

glm::vec3 anyPerpendicular(glm::vec3 n) {
    // Crossed with the axis it is least aligned with, so never near zero.
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, axis));
}

PixelRect unite(const PixelRect& a, const PixelRect& b) {
    if (a.width <= 0 || a.height <= 0) return b;
    if (b.width <= 0 || b.height <= 0) return a;
    const int x = std::min(a.x, b.x), y = std::min(a.y, b.y);
    return {x, y, std::max(a.x + a.width, b.x + b.width) - x, std::max(a.y + a.height, b.y + b.height) - y};
}

PixelRect pixelBounds(const glm::mat4& viewProj, const Sphere& sphere, glm::ivec2 viewport) {
    const PixelRect all{0, 0, viewport.x, viewport.y};
    // The box around the sphere holds it, and while the whole box lies in
    // front of the eye, its projection is the hull of its corners' ones.
    glm::vec2 lo(INFINITY), hi(-INFINITY);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 side{corner & 1 ? 1.0f : -1.0f, corner & 2 ? 1.0f : -1.0f, corner & 4 ? 1.0f : -1.0f};
        const glm::vec4 clip = viewProj * glm::vec4(sphere.center + sphere.radius * side, 1.0f);
        if (clip.w <= 1e-6f) return all;
        const glm::vec2 px = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(viewport);
        lo = glm::min(lo, px);
        hi = glm::max(hi, px);
    }
    // Clamped before the conversion, which a corner near the eye's plane overflows.
    const glm::vec2 limit = glm::vec2(viewport) + 2.0f;
    const glm::ivec2 first =
        glm::max(glm::ivec2(glm::floor(glm::clamp(lo, glm::vec2(-2.0f), limit))) - 1, glm::ivec2(0));
    const glm::ivec2 end = glm::min(glm::ivec2(glm::ceil(glm::clamp(hi, glm::vec2(-2.0f), limit))) + 1, viewport);
    if (end.x <= first.x || end.y <= first.y) return {};
    return {first.x, first.y, end.x - first.x, end.y - first.y};
}

} // namespace dimple
