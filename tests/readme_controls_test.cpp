// The README's Controls table, at the top where a newcomer looks, names every
// key the window gives a command (app/key_bindings.h): a key added without a
// row there fails here, not in a user's first hour.

#include "app/key_bindings.h"
#include "support/markdown.h"
#include "support/source_tree.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

namespace dimple::app {
namespace {

// A key as the README writes it; an unnamed one reads "GLFW key N", which no
// row has, so a new kind of key gets a name here before it passes.
std::string keyName(int key) {
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return std::string(1, char(key));
    if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return std::string(1, char(key));
    if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F25) return "F" + std::to_string(key - GLFW_KEY_F1 + 1);
    switch (key) {
    case GLFW_KEY_SPACE: return "Space";
    case GLFW_KEY_EQUAL: // '+' without Shift
    case GLFW_KEY_KP_ADD: return "+";
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: return "-";
    case GLFW_KEY_TAB: return "Tab";
    case GLFW_KEY_ESCAPE: return "Esc";
    case GLFW_KEY_HOME: return "Home";
    case GLFW_KEY_LEFT_ALT:
    case GLFW_KEY_RIGHT_ALT: return "Alt";
    default: return "GLFW key " + std::to_string(key);
    }
}

// Every key, alone, with Shift, with Ctrl and with Ctrl+Shift, that gives a
// command; a modifier that changes nothing is not named (Shift+Space is Space).
std::set<std::string> boundKeys() {
    std::set<std::string> names;
    for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key) {
        const auto alone = actionForKey({key, 0, true});
        const auto shift = actionForKey({key, GLFW_MOD_SHIFT, true});
        const auto ctrl = actionForKey({key, GLFW_MOD_CONTROL, true});
        const auto ctrlShift = actionForKey({key, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT, true});
        if (alone) names.insert(keyName(key));
        if (shift && shift != alone) names.insert("Shift+" + keyName(key));
        if (ctrl && ctrl != alone) names.insert("Ctrl+" + keyName(key));
        if (ctrlShift && ctrlShift != ctrl && ctrlShift != shift) names.insert("Ctrl+Shift+" + keyName(key));
    }
    return names;
}

// The keys a row's first cell names: "+ / - (keypad too)" names + and -,
// "right mouse button, Alt" names Alt.
std::set<std::string> rowKeys(const std::string& cell) {
    std::set<std::string> keys;
    std::string key;
    for (char c : cell + '/') {
        if (c == '/' || c == ',' || c == '(') {
            const std::size_t first = key.find_first_not_of(' ');
            if (first != std::string::npos) keys.insert(key.substr(first, key.find_last_not_of(' ') - first + 1));
            key.clear();
        } else {
            key += c;
        }
    }
    return keys;
}

TEST(ReadmeControls, NameEveryBoundKey) {
    const std::string controls = test::section(test::readText(test::sourcePath("README.md")), "## Controls");
    ASSERT_FALSE(controls.empty()) << "README.md has no \"## Controls\" section";
    std::set<std::string> listed;
    for (const std::string& cell : test::firstCells(controls)) listed.merge(rowKeys(cell));
    const std::set<std::string> bound = boundKeys();
    // The test's own reading: were these missing, every key would be.
    ASSERT_TRUE(bound.contains("Space") && bound.contains("Ctrl+Shift+Z") && bound.contains("+"));
    for (const std::string& key : bound)
        EXPECT_TRUE(listed.contains(key)) << key << " gives a command but has no row in README.md's Controls table";
}

} // namespace
} // namespace dimple::app
