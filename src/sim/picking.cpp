#include "sim/picking.h"

#include "core/view_math.h"

#include <algorithm>
#include <cmath>

namespace dimple {
namespace {

// Back faces a ray may pass through before it reaches the outside of a
// front face. A closed mesh seen from inside has one on the way out; more
// than this is not a mesh a mirror uses.
constexpr int kMaxBackFaces = 16;

} // namespace

std::optional<MirrorHit> pickMirror(const MeshBvh& bvh, const Ray& world, const glm::mat4& model) {
    const glm::mat4 toObject = glm::inverse(model);
    // Not renormalised, so t means the same in both spaces.
    const Ray ray{glm::vec3(toObject * glm::vec4(world.origin, 1.0f)), glm::mat3(toObject) * world.direction};
    float tMin = 0.0f;
    for (int i = 0; i <= kMaxBackFaces; ++i) {
        const std::optional<MeshHit> hit = bvh.firstHit(ray, tMin);
        if (!hit) return std::nullopt;
        if (hit->frontFacing) return MirrorHit{hit->t, hit->position, hit->normal};
        tMin = std::nextafter(hit->t, INFINITY);
    }
    return std::nullopt;
}

std::optional<MirrorPick> pickNearestMirror(std::span<const MirrorBody> mirrors, const Ray& world) {
    std::optional<MirrorPick> nearest;
    for (std::size_t m = 0; m < mirrors.size(); ++m) {
        const auto hit = pickMirror(mirrors[m].bvh, world, mirrors[m].model);
        if (hit && (!nearest || hit->t < nearest->hit.t)) nearest = MirrorPick{m, *hit};
    }
    return nearest;
}

std::optional<MirrorHit> pickFromCentre(const MeshBvh& bvh, glm::vec3 direction, const glm::mat4& model) {
    const glm::vec3 along = glm::inverse(glm::mat3(model)) * direction;
    if (!(glm::length(along) > 0.0f) || !std::isfinite(glm::length(along))) return std::nullopt;
    // From beyond the bounds, so the first hit is the outermost crossing,
    // towards their centre: the sphere's own, a mesh mirror's box centre,
    // which need not be its object-space origin.
    const glm::vec3 lo = bvh.boundsMin(), hi = bvh.boundsMax(), centre = 0.5f * (lo + hi);
    const float outside = 2.0f * std::max(glm::length(lo - centre), glm::length(hi - centre)) + 1.0f;
    const glm::vec3 offset = glm::normalize(along) * outside;
    const Ray ray{glm::vec3(model * glm::vec4(centre + offset, 1.0f)), glm::mat3(model) * -offset};
    return pickMirror(bvh, ray, model);
}

Crater craterAt(const MirrorHit& hit, float radiusM, float depthM, float metresPerUnit) {
    Crater crater{hit.position, hit.normal, radiusM / metresPerUnit, depthM / metresPerUnit};
    // Any unit vector in the tangent plane: a round crater never reads it.
    crater.along = anyPerpendicular(hit.normal);
    return crater;
}

} // namespace dimple
