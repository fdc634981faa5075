#pragma once
// What a run starts from: the scene (file or demo, with command-line
// overrides applied) and the mirror's normal map.

#include "render/frame.h"
#include "scene/normal_map_file.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace dimple::app {

// What the user asked to load, from the command line.
struct SceneOptions {
    std::string scenePath;     // empty: the demo scene
    std::string normalMapPath; // overrides ball.normal_map
    glm::ivec2 size{1280, 720};
    std::optional<ReflectionMode> reflections;
    std::optional<glm::vec3> cameraPosition;
    std::optional<glm::vec3> cameraTarget;
    int cameraIndex = -1;   // --camera-index, a glTF scene's camera; -1: its first, else framed on the model
    std::string mirrorMesh; // --mirror-mesh FILE[:NODE]: replaces the ball with that mesh, placed as in its file
    bool operator==(const SceneOptions&) const = default;
};

// The built-in map's size; assets/flat_normal.png is the same map as a file
// to start hand-editing from. 2:1, the sphere's UV layout; a mesh mirror's
// is square, as UV atlases are: 1024 x 1024 texels, 4 MiB of 8-bit RGBA,
// gives a crater of 0.15 m on a one-metre mesh a hundred texels across.
inline constexpr int kDefaultNormalMapWidth = 1024;

struct Session {
    Scene scene;
    std::string normalMapPath; // empty: the built-in flat map
    NormalMapImage normalMap;
};

// --mirror-mesh's FILE[:NODE]: a value that is itself a .glb or .gltf path
// is all file; otherwise the node follows the last colon.
MirrorMeshSource mirrorMeshArgument(const std::string& value);

// A scenePath ending .glb or .gltf (any case) opens that file as the whole
// world (scene/gltf_world.h); anything else is a scene file.
Result<Session> loadSession(const SceneOptions& options, int maxTextureSize);

// What a run tells the person once it has loaded: the normal map's warning
// (a photo loaded as one), then modelWarnings.
std::vector<std::string> sessionWarnings(const Session& session);
// Each glTF file's warnings, once per file: "FILE: what was ignored".
std::vector<std::string> modelWarnings(const Scene& scene);

// The camera the scene (and any override) asks for.
render::CameraPose initialCamera(const Scene& scene);
// A camera turned about the vertical through `target`: the turntable of
// `bench --orbit` and `render --camera-orbit`.
render::CameraPose orbited(const render::CameraPose& start, glm::vec3 target, float degrees);

} // namespace dimple::app
