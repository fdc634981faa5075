#pragma once
// Where a ray in the world meets the mirror, answered exactly against its
// mesh (not a sphere formula), in the mirror's object space: that is where
// craters live, so they stay put when the mirror moves.

#include "sim/crater.h"
#include "sim/mesh_bvh.h"

#include <glm/glm.hpp>

#include <optional>
#include <span>

namespace dimple {

struct MirrorHit {
    float t;            // along the world ray, in units of its direction
    glm::vec3 position; // object space, on the mesh
    glm::vec3 normal;   // object space, unit, outward
};

// A mirror as sim/ sees it: its mesh's BVH and where it stands; an index
// into a list of these is an index into Scene::mirrors.
struct MirrorBody {
    const MeshBvh& bvh;
    glm::mat4 model; // object -> world: a similarity (uniform scale, rotation, translation)
};

// The first place the ray meets the mirror's outside, with `model` taking
// object to world space. Faces seen from behind are passed through: from
// inside the mirror nothing of it is visible (the mirror pass draws
// nothing), so nothing is hit. A zero or non-finite direction never hits.
std::optional<MirrorHit> pickMirror(const MeshBvh& bvh, const Ray& world, const glm::mat4& model);

// The nearest of the mirrors the ray meets (pickMirror on each), and which.
struct MirrorPick {
    std::size_t mirror;
    MirrorHit hit;
};
std::optional<MirrorPick> pickNearestMirror(std::span<const MirrorBody> mirrors, const Ray& world);

// Where the ray from the mirror's centre (its mesh's bounding-box centre)
// along `direction` (world space) leaves its surface: cast from outside,
// back toward the centre. The
// `--crater X,Y,Z` placement.
std::optional<MirrorHit> pickFromCentre(const MeshBvh& bvh, glm::vec3 direction, const glm::mat4& model);

// A round crater at a hit, sized in metres on a mirror of `metresPerUnit`
// (its radius, for the unit-sphere mirror).
Crater craterAt(const MirrorHit& hit, float radiusM, float depthM, float metresPerUnit);

} // namespace dimple
