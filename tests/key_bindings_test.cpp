// Each key the help lists does what it says, and the keys it does not list,
// or lists for something else (S moves the camera), are no command.

#include "app/key_bindings.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace dimple::app {
namespace {

struct Binding {
    const char* name;
    KeyEvent key;
    std::optional<Action> action;
};

constexpr int kCtrl = GLFW_MOD_CONTROL, kShift = GLFW_MOD_SHIFT;

const Binding kBindings[] = {
    {"Space", {GLFW_KEY_SPACE, 0, true}, Action::Crater},
    {"Plus", {GLFW_KEY_EQUAL, kShift, true}, Action::GrowCrater},
    {"Equals", {GLFW_KEY_EQUAL, 0, true}, Action::GrowCrater},
    {"KeypadPlus", {GLFW_KEY_KP_ADD, 0, true}, Action::GrowCrater},
    {"Minus", {GLFW_KEY_MINUS, 0, true}, Action::ShrinkCrater},
    {"KeypadMinus", {GLFW_KEY_KP_SUBTRACT, 0, true}, Action::ShrinkCrater},
    {"CtrlZ", {GLFW_KEY_Z, kCtrl, true}, Action::Undo},
    {"CtrlShiftZ", {GLFW_KEY_Z, kCtrl | kShift, true}, Action::Redo},
    {"ZAlone", {GLFW_KEY_Z, 0, true}, std::nullopt},
    {"R", {GLFW_KEY_R, 0, true}, Action::Reset},
    {"CtrlR", {GLFW_KEY_R, kCtrl, true}, Action::RecoverAutosave},
    {"CtrlD", {GLFW_KEY_D, kCtrl, true}, Action::DiscardAutosave},
    {"DAloneMoves", {GLFW_KEY_D, 0, true}, std::nullopt},
    {"L", {GLFW_KEY_L, 0, true}, Action::LoadOffered},
    {"CtrlS", {GLFW_KEY_S, kCtrl, true}, Action::Save},
    {"SAloneMoves", {GLFW_KEY_S, 0, true}, std::nullopt},
    {"WMoves", {GLFW_KEY_W, 0, true}, std::nullopt},
    {"N", {GLFW_KEY_N, 0, true}, Action::ToggleNormals},
    {"C", {GLFW_KEY_C, 0, true}, Action::ToggleReflections},
    {"Tab", {GLFW_KEY_TAB, 0, true}, Action::TogglePanel},
    {"F1", {GLFW_KEY_F1, 0, true}, Action::ToggleHelp},
    {"F12", {GLFW_KEY_F12, 0, true}, Action::Screenshot},
    {"ShiftF12", {GLFW_KEY_F12, GLFW_MOD_SHIFT, true}, Action::ScreenshotWithOverlays},
    {"Home", {GLFW_KEY_HOME, 0, true}, Action::ResetCamera},
    {"P", {GLFW_KEY_P, 0, true}, Action::PrintCamera},
    {"LeftAlt", {GLFW_KEY_LEFT_ALT, 0, true}, Action::ToggleCursor},
    {"RightAlt", {GLFW_KEY_RIGHT_ALT, 0, true}, Action::ToggleCursor},
    {"Escape", {GLFW_KEY_ESCAPE, 0, true}, Action::Quit},
    {"SpaceReleased", {GLFW_KEY_SPACE, 0, false}, std::nullopt},
    {"CtrlSReleased", {GLFW_KEY_S, kCtrl, false}, std::nullopt},
};

class KeyBinding : public testing::TestWithParam<Binding> {};

TEST_P(KeyBinding, GivesItsCommand) {
    const Binding& b = GetParam();
    EXPECT_EQ(actionForKey(b.key), b.action);
}

INSTANTIATE_TEST_SUITE_P(Keys, KeyBinding, testing::ValuesIn(kBindings),
                         [](const testing::TestParamInfo<Binding>& info) { return info.param.name; });

// While the window asks before replacing a file.
const Binding kAnswers[] = {
    {"O", {GLFW_KEY_O, 0, true}, Action::SaveOverwrite},
    {"A", {GLFW_KEY_A, 0, true}, Action::SaveAs},
    {"Escape", {GLFW_KEY_ESCAPE, 0, true}, Action::SaveCancel},
    {"CtrlSIsNoAnswer", {GLFW_KEY_S, kCtrl, true}, std::nullopt},
    {"CtrlOIsNoAnswer", {GLFW_KEY_O, kCtrl, true}, std::nullopt},
    {"OReleased", {GLFW_KEY_O, 0, false}, std::nullopt},
};

class AnswerKey : public testing::TestWithParam<Binding> {};

TEST_P(AnswerKey, GivesItsAnswer) {
    const Binding& b = GetParam();
    EXPECT_EQ(answerForKey(b.key), b.action);
}

INSTANTIATE_TEST_SUITE_P(Keys, AnswerKey, testing::ValuesIn(kAnswers),
                         [](const testing::TestParamInfo<Binding>& info) { return info.param.name; });

// The left button is the trigger, down and up, so that a click shorter than
// a frame still shoots; the right one frees the cursor on its way down.
TEST(ButtonBinding, LeftPullsAndReleasesTheTriggerRightTogglesTheCursor) {
    EXPECT_EQ(actionForButton({GLFW_MOUSE_BUTTON_LEFT, true}), Action::PullTrigger);
    EXPECT_EQ(actionForButton({GLFW_MOUSE_BUTTON_LEFT, false}), Action::ReleaseTrigger);
    EXPECT_EQ(actionForButton({GLFW_MOUSE_BUTTON_RIGHT, true}), Action::ToggleCursor);
    EXPECT_EQ(actionForButton({GLFW_MOUSE_BUTTON_RIGHT, false}), std::nullopt);
    EXPECT_EQ(actionForButton({GLFW_MOUSE_BUTTON_MIDDLE, true}), std::nullopt);
}

} // namespace
} // namespace dimple::app
