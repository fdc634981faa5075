#pragma once
// A glTF file's mesh as the mirror's body (ball.mesh, --mirror-mesh): its
// triangles in dimple's vertex layout with UVs and tangent frames, and the
// material's normal texture when it has one. Errors are the user's: one
// line, "FILE: what is wrong".

#include "core/result.h"
#include "scene/mesh.h"
#include "scene/normal_map_file.h"
#include "scene/scene.h"

#include <optional>
#include <string>

namespace dimple {

// Picking, the BVH and the crater stamp scale with the triangles; a frame's
// pick stays well under a millisecond at this size (README: Mesh mirrors).
inline constexpr std::size_t kMaxMirrorTriangles = 2'000'000;

struct MirrorMesh {
    // In metres, unrotated: the node's world transform in its file and
    // ball.scale are applied, so the mirror's model matrix is rigid
    // (ball.position, ball.rotation_deg) and craters keep their metres.
    // UVs in scene/mesh.h's layout: v up the image (glTF's flipped).
    Mesh mesh;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; // of mesh's positions
    bool tangentsGenerated = false;             // the file gave no TANGENT (scene/tangents.h)
    float uvOverlap = 0.0f;                     // scene/uv_overlap.h
    // The material's normalTexture, its scale applied; none when it has none.
    std::optional<NormalMapImage> normalTexture;
    std::vector<std::string> warnings; // one line each, the file's own and the overlap's
};

// The mesh of the node named `node`, or with an empty name the file's only
// mesh, placed by the node's world transform and then scaled by `scale`.
Result<MirrorMesh> loadMirrorMesh(const std::string& path, const std::string& node, glm::vec3 scale);

// Loads mirror.meshSource into mirror.mesh and sets the capture centre and
// bounding radius the rest of the renderer reads: center is capture_center,
// else the placed bounding box's centre; radius reaches every vertex from it.
Status loadMirrorBody(MirrorDesc& mirror);

} // namespace dimple
