#pragma once
// The scene file's `ball`: the one mirror, a sphere (center, radius) or a
// glTF mesh (mesh, placed by position, rotation_deg and scale), and what
// both share: its normal map, tint, reflectance and reflection mode.

#include "scene/json_read.h"
#include "scene/scene.h"

namespace dimple {

// Throws json_read::Invalid. A mesh's path is kept as written: the scene
// reader resolves it against the scene's folder and loads it.
MirrorDesc readBall(const json_read::json& v);

} // namespace dimple
