#pragma once
// Which key does what. Every key that is a command becomes an Action here,
// the same Action the panel's buttons give, so a command does the same,
// on-screen note included, whichever gave it. The movement keys are held
// rather than pressed, and are read as they are held (app/fly_camera.h).

#include "app/commands.h"

#include <optional>

namespace dimple::app {

// A key's GLFW code and modifier bits, as the window reports them.
struct KeyEvent {
    int key;
    int mods;
    bool pressed; // false: released
};

// A mouse button's GLFW code, as the window reports it.
struct ButtonEvent {
    int button;
    bool pressed; // false: released
};

// Space: a crater at the crosshair; +/- (keypad too): grow / shrink the
// next crater; Ctrl+Z undo; Ctrl+Shift+Z redo; R reset; Ctrl+S save; L
// loads the normal_map.png offered at start; Ctrl+R / Ctrl+D recover /
// discard an autosave that was not restored; N normals; C centre /
// corrected; Tab panel; F1 help; F9 start / stop recording; F12 screenshot; Home camera to its start;
// P print the camera as flags; Alt frees the cursor;
// Escape quits. Releases, and any other key, are nothing.
std::optional<Action> actionForKey(const KeyEvent& key);

// While the window asks before replacing a file, keys answer instead: O
// overwrites, A saves as the name it suggests, Escape cancels.
std::optional<Action> answerForKey(const KeyEvent& key);

// The left button pulls the trigger and lets it go; a right press frees or
// captures the cursor. Any other button is nothing.
std::optional<Action> actionForButton(const ButtonEvent& button);

} // namespace dimple::app
