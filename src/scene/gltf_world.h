#pragma once
// What a scene takes from glTF files: a file opened as the whole world
// (`--scene model.glb`), and the lights of the files it places.

#include "core/result.h"
#include "scene/gltf_asset.h"
#include "scene/scene.h"

#include <string>
#include <string_view>

namespace dimple {

// .glb or .gltf, in any case: what --scene and a dropped file open as glTF.
bool isGltfPath(std::string_view path);

// A KHR_lights_punctual light in the scene's units (sRGB colour, intensity /
// pi: see Light), moved by `placement`, as objectPlacement gives it. A
// placement that scales scales the range by its largest axis.
Light sceneLight(const GltfLight& light, const glm::mat4& placement);

// The file as one Model object at the origin, under the demo's sky and
// light (replaced by the file's lights if it has any) and with its ball
// placed by model_view.h's rule. The camera is the file's perspective camera
// `cameraIndex` (--camera-index), or with -1 its first, else one framed on
// the model. An index past its cameras is an error naming how many it has.
Result<Scene> loadGltfWorld(const std::string& path, int cameraIndex = -1);

} // namespace dimple
