#pragma once
// The interactive program: a window, a fly camera, and the mirror to dent.

#include "app/session.h"

namespace dimple::app {

struct WindowSettings {
    glm::ivec2 size{1280, 720};
    int fpsCap = 100; // 0: uncapped
    int frames = 0;   // 0: until closed
    std::string screenshotPath;
    int cubeSize = 0; // 0: auto
};

// Returns the process exit status.
int runWindowApp(Session session, const WindowSettings& settings);

} // namespace dimple::app
