#include "app/test_events.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <charconv>
#include <utility>

namespace dimple::app {

namespace {

int keyNamed(std::string_view name) {
    static const std::pair<std::string_view, int> kNamed[] = {
        {"F1", GLFW_KEY_F1},         {"F12", GLFW_KEY_F12},          {"Tab", GLFW_KEY_TAB},
        {"Escape", GLFW_KEY_ESCAPE}, {"Space", GLFW_KEY_SPACE},      {"Alt", GLFW_KEY_LEFT_ALT},
        {"Plus", GLFW_KEY_KP_ADD},   {"Minus", GLFW_KEY_KP_SUBTRACT}};
    for (const auto& [n, key] : kNamed)
        if (n == name) return key;
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
    return 0;
}

Result<ScriptedEvent> parseEvent(std::string_view entry) {
    const auto at = entry.rfind('@');
    const auto bad = [entry](std::string_view why) {
        return Error{fmt::format("DIMPLE_TEST_EVENTS: '{}': {}", entry, why)};
    };
    if (at == std::string_view::npos) return bad("expected EVENT@FRAME");
    ScriptedEvent event{0, 0, {}};
    const std::string_view frame = entry.substr(at + 1), what = entry.substr(0, at);
    const auto [end, ec] = std::from_chars(frame.data(), frame.data() + frame.size(), event.frame);
    if (ec != std::errc() || end != frame.data() + frame.size() || event.frame < 1)
        return bad("the frame is not a number from 1");
    if (what.starts_with("drop=")) {
        event.droppedPath = std::string(what.substr(5));
        if (event.droppedPath.empty()) return bad("drop= needs a path");
        return event;
    }
    event.key = keyNamed(what);
    if (event.key == 0) return bad("unknown key");
    return event;
}

} // namespace

Result<std::vector<ScriptedEvent>> parseTestEvents(std::string_view text) {
    std::vector<ScriptedEvent> events;
    while (!text.empty()) {
        const auto comma = text.find(',');
        auto event = parseEvent(text.substr(0, comma));
        if (!event) return event.error();
        events.push_back(std::move(event).value());
        text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    }
    return events;
}

void addScriptedInput(const std::vector<ScriptedEvent>& events, int frame, InputState& input) {
    for (const ScriptedEvent& e : events) {
        if (e.frame != frame) continue;
        if (e.key)
            input.keys.push_back({e.key, 0, true});
        else
            input.droppedPaths.push_back(e.droppedPath);
    }
}

} // namespace dimple::app
