#pragma once
// Input a test can script without a person at the keyboard: the
// DIMPLE_TEST_EVENTS environment variable lists events and the frame (from
// 1) whose input they join, e.g. "F1@2,Tab@3,drop=/tmp/map.png@4". Events
// are key names (F1, F12, Tab, Escape, Space, Alt, Plus, Minus, and single letters: a
// press, no release) or drop=PATH, which arrives as a file dropped on the
// window. Hidden from --help; the window tests use it.

#include "app/window.h"
#include "core/result.h"

#include <string_view>
#include <vector>

namespace dimple::app {

struct ScriptedEvent {
    int frame;
    int key = 0; // a GLFW key, 0 for a drop
    std::string droppedPath;
};

// Errors name the entry that is wrong.
Result<std::vector<ScriptedEvent>> parseTestEvents(std::string_view text);

// Adds the events for `frame` to what the window delivered.
void addScriptedInput(const std::vector<ScriptedEvent>& events, int frame, InputState& input);

} // namespace dimple::app
