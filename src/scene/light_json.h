#pragma once
// The scene file's lights: `lights` (a list of directional, point and spot
// lights), `light` (the older shorthand for one directional light) and the
// `ambient` term, which either may sit beside.

#include "scene/json_read.h"
#include "scene/scene.h"

namespace dimple {

// Reads them from the top level's fields into the scene, keeping the
// defaults for what is not given. Throws json_read::Invalid.
void readLights(const json_read::Fields& top, Scene& scene);

} // namespace dimple
