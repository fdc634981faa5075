#pragma once
// The mirror as a glTF binary for other tools (Blender, three.js):
// its mesh with UVs and tangents, its current normal map embedded as a PNG,
// a mirror material (metallic 1, roughness 0, base colour white), and its
// placement in the scene as its node's matrix, so `--mirror-mesh F.glb` in
// the same scene puts it back where it was.

#include "core/result.h"
#include "scene/mesh.h"
#include "scene/normal_map_file.h"

#include <cstdint>
#include <string>
#include <vector>

namespace dimple {

// `mesh` in its own frame (UVs in scene/mesh.h's layout, flipped back to
// glTF's here), `placement` its object -> world matrix.
Result<std::vector<std::uint8_t>> encodeMirrorGlb(const Mesh& mesh, const glm::mat4& placement,
                                                  const NormalMapImage& map);

// encodeMirrorGlb, written atomically (core/atomic_file.h).
Status saveMirrorGlb(const std::string& path, const Mesh& mesh, const glm::mat4& placement, const NormalMapImage& map);

} // namespace dimple
