#pragma once
// The interactive program: a window, a fly camera, and the mirror to dent.

#include "app/screenshot.h"
#include "app/session.h"
#include "app/surface_editor.h"
#include "sim/projectiles.h"

namespace dimple::app {

struct WindowSettings {
    glm::ivec2 size{1280, 720};
    // Given on the command line: each wins over settings.json's, alone.
    bool sizeGiven = false;
    bool craterRadiusGiven = false;
    bool craterDepthGiven = false;
    render::MirrorView mirrorView = render::MirrorView::Shaded;
    int fpsCap = 100; // 0: uncapped
    int frames = 0;   // 0: until closed
    std::string screenshotPath;
    PictureEncoding screenshotEncoding; // --screenshot's; F12 always writes PNG
    int cubeSize = 0;                   // 0: auto
    // Craters pressed before the first frame (directions from the ball's
    // centre), the size Space presses, and where Ctrl+S saves (empty: the
    // map's own file).
    std::vector<glm::vec3> craterDirections;
    CraterSize craterSize;
    std::string saveNormalMapPath;
    std::string saveGltfPath; // --save-gltf: the mirror as a .glb when the window closes
    // Left-button shots, and those fired at time 0 toward these world points
    // (a point at the camera fails the start, as in `dimple render`).
    ProjectileSettings projectiles;
    std::vector<glm::vec3> shootAt;
};

// The largest normal map side the window loads. Its scene and map load
// before the window opens, with no GL to ask, so this is fixed: the largest
// any GL 4.5 implementation is likely to take; a larger map fails to upload.
inline constexpr int kWindowMaxTextureSize = 16384;

// Returns the process exit status. Reads settings.json (see settings.h)
// before opening and writes it on the way out.
int runWindowApp(Session session, const WindowSettings& settings);

} // namespace dimple::app
