#pragma once
// Input a test can script without a person at the keyboard: the
// DIMPLE_TEST_EVENTS environment variable lists events and the frame (from
// 1) whose input they join, e.g. "F1@2,Tab@3,Ctrl+S@4,drop=/tmp/map.png@5";
// FRAME may be a range A-B, one event per frame. Events:
// - key names (F1, F9, F12, Tab, Escape, Space, Alt, Plus, Minus, and single
//   letters), each optionally after Ctrl+ and/or Shift+: a press, no release;
// - drop=PATH: a file dropped on the window;
// - minimise: the framebuffer reads 0x0 that frame, as GLFW reports it for
//   a minimised window (a virtual X server has no window manager to do it);
// - unfocus: the window loses the keyboard focus;
// - resize=WxH: the window is resized, for real.
// Hidden from --help; the window tests use it.

#include "app/window.h"
#include "core/result.h"

#include <optional>
#include <string_view>
#include <vector>

namespace dimple::app {

struct ScriptedEvent {
    enum class Kind { Key, Drop, Minimise, Unfocus, Resize };
    int frame = 0;
    Kind kind = Kind::Key;
    int key = 0; // a GLFW key
    int mods = 0;
    std::string droppedPath{};
    glm::ivec2 size{0};
};

// Errors name the entry that is wrong.
Result<std::vector<ScriptedEvent>> parseTestEvents(std::string_view text);

// Adds the events for `frame` to what the window delivered.
void addScriptedInput(const std::vector<ScriptedEvent>& events, int frame, InputState& input);

// The size `frame` asks the window to take, if it does.
std::optional<glm::ivec2> scriptedResize(const std::vector<ScriptedEvent>& events, int frame);

} // namespace dimple::app
