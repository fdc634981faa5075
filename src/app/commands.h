#pragma once
// What keys, the panel's buttons, dropped files and scripted test input all
// become: the window applies each the same way whichever gave it.

#include <string>

namespace dimple::app {

enum class Action {
    Quit,
    Screenshot,
    ToggleNormals,
    ToggleReflections,
    TogglePanel,
    ToggleHelp,
    ToggleCursor,
    Crater,      // at the crosshair
    PullTrigger, // shoots while the cursor is captured
    ReleaseTrigger,
    GrowCrater,
    ShrinkCrater,
    Undo,
    Redo,
    Reset,
    Save,
    SaveAs,        // path
    LoadNormalMap, // path
    LoadScene,     // path
    LoadDropped,   // path: a .png as the normal map, a .json as the scene
};

struct Command {
    Action action;
    std::string path = {};
};

} // namespace dimple::app
