#pragma once
// What keys, the panel's buttons, dropped files and scripted test input all
// become: the window applies each the same way whichever gave it.

#include <string>

namespace dimple::app {

enum class Action {
    Quit,
    Screenshot,             // the scene alone: no panel, help, notes or crosshair
    ScreenshotWithOverlays, // the window as it looks
    ToggleRecording,        // the window's frames to an MP4 (app/recording.h)
    ToggleNormals,
    ToggleReflections,
    TogglePanel,
    ToggleHelp,
    ToggleCursor,
    ResetCamera, // to the scene's start, or the command line's
    PrintCamera, // as the flags that show this view again
    Crater,      // at the crosshair
    PullTrigger, // shoots while the cursor is captured
    ReleaseTrigger,
    GrowCrater,
    ShrinkCrater,
    Undo,
    Redo,
    Reset,
    Save,
    SaveAs, // path
    // The answers when a save would replace a file this session did not
    // load or write (SaveAs, with the question's path, is the third).
    SaveOverwrite,
    SaveCancel,
    LoadOffered,     // the normal_map.png an earlier session left here
    RecoverAutosave, // an autosave that was not restored: put it on the map
    DiscardAutosave, // or delete it
    LoadNormalMap,   // path
    LoadScene,       // path
    LoadDropped,     // path: a .png as the normal map, a .json as the scene
    ExportGltf,      // the mirror, dented, to --save-gltf's file now
};

struct Command {
    Action action;
    std::string path = {};
};

} // namespace dimple::app
