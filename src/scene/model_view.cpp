#include "scene/model_view.h"

#include "core/view_math.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace dimple {
namespace {

// Visits every triangle of every placed mesh, in world coordinates.
template <typename Visit> void forEachTriangle(const GltfAsset& asset, Visit&& visit) {
    for (const GltfInstance& instance : asset.instances) {
        const auto place = [&instance](glm::vec3 p) { return glm::vec3(instance.world * glm::vec4(p, 1.0f)); };
        for (const GltfPrimitive& p : asset.meshes[std::size_t(instance.mesh)].primitives)
            for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3)
                visit(place(p.positions[p.indices[i]]), place(p.positions[p.indices[i + 1]]),
                      place(p.positions[p.indices[i + 2]]));
    }
}

// Möller and Trumbore's test, from either side: a room's walls face in.
std::optional<float> rayHit(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 e1 = b - a, e2 = c - a, p = glm::cross(dir, e2);
    const float det = glm::dot(e1, p);
    if (det == 0.0f) return std::nullopt; // parallel to the triangle, or a degenerate one
    const glm::vec3 s = origin - a, q = glm::cross(s, e1);
    const float u = glm::dot(s, p) / det, v = glm::dot(dir, q) / det;
    if (u < 0.0f || v < 0.0f || u + v > 1.0f) return std::nullopt;
    const float t = glm::dot(e2, q) / det;
    return t > 0.0f ? std::optional<float>(t) : std::nullopt;
}

std::optional<float> firstHit(const GltfAsset& asset, glm::vec3 origin, glm::vec3 dir) {
    std::optional<float> nearest;
    forEachTriangle(asset, [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        if (const auto t = rayHit(origin, dir, a, b, c); t && (!nearest || *t < *nearest)) nearest = t;
    });
    return nearest;
}

// The point of triangle abc nearest p: which of the corners, edges or the
// inside is nearest follows from the signs of p's projections on the edges.
glm::vec3 nearestOnTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a, bp = p - b, cp = p - c;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return a;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return b;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return c;
    // Barycentric weights, each the signed area opposite its corner.
    const float wc = d1 * d4 - d3 * d2, wb = d5 * d2 - d1 * d6, wa = d3 * d6 - d5 * d4;
    if (wc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + ab * (d1 / (d1 - d3));
    if (wb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + ac * (d2 / (d2 - d6));
    if (wa <= 0.0f && d4 >= d3 && d5 >= d6) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    return a + (ab * wb + ac * wc) / (wa + wb + wc);
}

float distanceToTriangles(const GltfAsset& asset, glm::vec3 p) {
    float nearest = std::numeric_limits<float>::infinity();
    forEachTriangle(asset, [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        // A degenerate triangle divides by zero above and gives NaN, which
        // compares false: it covers nothing, so it keeps nothing away.
        if (const float d = glm::distance(p, nearestOnTriangle(p, a, b, c)); d < nearest) nearest = d;
    });
    return nearest;
}

glm::vec3 boundsCentre(const GltfAsset& asset) { return 0.5f * (asset.boundsMin + asset.boundsMax); }

} // namespace

Camera cameraFrom(const GltfCamera& source) {
    Camera camera;
    camera.position = glm::vec3(source.world[3]);
    camera.target = camera.position + glm::normalize(glm::vec3(source.world * glm::vec4(0, 0, -1, 0)));
    camera.fovYDeg = glm::degrees(source.yfovRad);
    return camera;
}

Camera framedCamera(const GltfAsset& asset) {
    Camera camera;
    const float extent = 0.5f * glm::distance(asset.boundsMin, asset.boundsMax);
    const float radius = extent > 0.0f ? extent : 1.0f; // an empty model: any view will do
    // The sphere subtends the angle whose tangent is kModelShare of the half-frame's.
    const float angle = std::atan(kModelShare * std::tan(glm::radians(camera.fovYDeg) * 0.5f));
    camera.target = boundsCentre(asset);
    camera.position = camera.target + glm::normalize(glm::vec3(0.0f, 0.25f, 1.0f)) * (radius / std::sin(angle));
    return camera;
}

MirrorDesc placeBall(const GltfAsset& asset, const Camera& camera) {
    const glm::vec3 forward = glm::normalize(camera.target - camera.position);
    // The view's right and up in the world are the rows of its rotation.
    const glm::mat4 view = lookAlong(camera.position, forward);
    const glm::vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
    const float tanHalf = std::tan(glm::radians(camera.fovYDeg) * 0.5f);
    const glm::vec3 aim = glm::normalize(forward + tanHalf * (kBallAim.x * right + kBallAim.y * up));

    const std::optional<float> hit = firstHit(asset, camera.position, aim);
    float distance = hit ? 0.5f * *hit : glm::distance(camera.position, boundsCentre(asset));
    if (distance == 0.0f) distance = 1.0f; // no triangles, and the camera at their bounds: anywhere is free
    MirrorDesc ball;
    ball.center = camera.position + aim * distance;
    // In the camera's axes: how far the ball's centre is inside the sides
    // of a square frame, which only a field of view wider than about 80
    // degrees brings nearer than kBallShare.
    const glm::vec3 c = ball.center - camera.position;
    const float depth = glm::dot(c, forward);
    const float side = std::max(std::abs(glm::dot(c, right)), std::abs(glm::dot(c, up)));
    const float inFrame = (tanHalf * depth - side) / std::sqrt(1.0f + tanHalf * tanHalf);
    ball.radius =
        std::min({kBallShare * tanHalf * depth, inFrame, kBallClearance * distanceToTriangles(asset, ball.center)});
    return ball;
}

} // namespace dimple
