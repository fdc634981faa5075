#pragma once
// Scene files: JSON text to a checked Scene. Every mistake a person can make in
// the file comes back as one Error line that says where it is: SOURCE:LINE:COL
// for broken JSON, SOURCE: json.path for a value the scene cannot use.

#include "core/result.h"
#include "scene/scene.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace dimple {

// A scene is a few kilobytes; anything near this is a wrong file, not a scene.
inline constexpr std::size_t kMaxSceneBytes = std::size_t{16} << 20;
// Scenes nest five deep (scene/json_document.h says why the text is checked).
inline constexpr int kMaxSceneNesting = 64;

// Parses scene JSON text. `source` names the text in error messages, and a
// relative ball.normal_map, ball.mesh path or gltf object's path resolves against source's
// directory: pass the file's path. A source with no directory ("scene.json",
// "<stdin>") keeps the path as written. The glTF files the objects name are
// loaded here, each once, into Scene::models; one that fails to load gives
// "SOURCE: objects[i].path: " and the loader's own line; ball.mesh is loaded
// too (scene/mirror_mesh.h), its errors after "SOURCE: ball.mesh: ".
Result<Scene> parseScene(std::string_view text, const std::string& source);

// Reads and parses a scene file; one that cannot be read gives
// "PATH: cannot read: <strerror>".
Result<Scene> loadSceneFile(const std::string& path);

// The reflection modes by the names a scene file and --reflections take:
// "centre", or "center" as the scene's own keys spell it, and "corrected".
std::optional<ReflectionMode> reflectionModeNamed(std::string_view name);
// The name a report writes: "centre" or "corrected".
const char* reflectionModeName(ReflectionMode mode);

} // namespace dimple
