#include "app/key_bindings.h"

#include <GLFW/glfw3.h>

namespace dimple::app {

std::optional<Action> actionForKey(const KeyEvent& key) {
    if (!key.pressed) return std::nullopt;
    const bool ctrl = key.mods & GLFW_MOD_CONTROL;
    const bool shift = key.mods & GLFW_MOD_SHIFT;
    switch (key.key) {
    case GLFW_KEY_SPACE: return Action::Crater;
    case GLFW_KEY_EQUAL: // '+' is Shift+'=' on most layouts; either will do
    case GLFW_KEY_KP_ADD: return Action::GrowCrater;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return Action::ShrinkCrater;
    case GLFW_KEY_Z:
        if (!ctrl) return std::nullopt;
        return shift ? Action::Redo : Action::Undo;
    case GLFW_KEY_R: return ctrl ? Action::RecoverAutosave : Action::Reset;
    case GLFW_KEY_D:
        if (!ctrl) return std::nullopt; // D alone moves the camera right
        return Action::DiscardAutosave;
    case GLFW_KEY_L: return Action::LoadOffered;
    case GLFW_KEY_S:
        if (!ctrl) return std::nullopt; // S alone moves the camera back
        return Action::Save;
    case GLFW_KEY_G:
        if (!ctrl) return std::nullopt;
        return Action::ExportGltf;
    case GLFW_KEY_N: return Action::ToggleNormals;
    case GLFW_KEY_C: return Action::ToggleReflections;
    case GLFW_KEY_TAB: return Action::TogglePanel;
    case GLFW_KEY_F1: return Action::ToggleHelp;
    case GLFW_KEY_F9: return Action::ToggleRecording;
    case GLFW_KEY_F12: return shift ? Action::ScreenshotWithOverlays : Action::Screenshot;
    case GLFW_KEY_HOME: return Action::ResetCamera;
    case GLFW_KEY_P: return Action::PrintCamera;
    case GLFW_KEY_LEFT_ALT:
    case GLFW_KEY_RIGHT_ALT: return Action::ToggleCursor;
    case GLFW_KEY_ESCAPE: return Action::Quit;
    default: return std::nullopt;
    }
}

std::optional<Action> answerForKey(const KeyEvent& key) {
    if (!key.pressed || key.mods != 0) return std::nullopt;
    switch (key.key) {
    case GLFW_KEY_O: return Action::SaveOverwrite;
    case GLFW_KEY_A: return Action::SaveAs;
    case GLFW_KEY_ESCAPE: return Action::SaveCancel;
    default: return std::nullopt;
    }
}

std::optional<Action> actionForButton(const ButtonEvent& button) {
    switch (button.button) {
    case GLFW_MOUSE_BUTTON_LEFT: return button.pressed ? Action::PullTrigger : Action::ReleaseTrigger;
    case GLFW_MOUSE_BUTTON_RIGHT: return button.pressed ? std::optional(Action::ToggleCursor) : std::nullopt;
    default: return std::nullopt;
    }
}

} // namespace dimple::app
