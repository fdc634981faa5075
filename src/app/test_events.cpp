#include "app/test_events.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <charconv>
#include <utility>

namespace dimple::app {

namespace {

// The most frames one range may name: a typo like 5-50000 is an error, not
// a script of fifty thousand events.
constexpr int kMaxRange = 10000;

int keyNamed(std::string_view name) {
    static const std::pair<std::string_view, int> kNamed[] = {
        {"F1", GLFW_KEY_F1},        {"F9", GLFW_KEY_F9},         {"F12", GLFW_KEY_F12},
        {"Tab", GLFW_KEY_TAB},      {"Escape", GLFW_KEY_ESCAPE}, {"Space", GLFW_KEY_SPACE},
        {"Alt", GLFW_KEY_LEFT_ALT}, {"Plus", GLFW_KEY_KP_ADD},   {"Minus", GLFW_KEY_KP_SUBTRACT}};
    for (const auto& [n, key] : kNamed)
        if (n == name) return key;
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
    return 0;
}

bool parseInt(std::string_view text, int& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

// What happens, without the frame.
Result<ScriptedEvent> parseWhat(std::string_view what, const auto& bad) {
    ScriptedEvent event;
    if (what.starts_with("drop=")) {
        event.kind = ScriptedEvent::Kind::Drop;
        event.droppedPath = std::string(what.substr(5));
        if (event.droppedPath.empty()) return bad("drop= needs a path");
        return event;
    }
    if (what.starts_with("resize=")) {
        event.kind = ScriptedEvent::Kind::Resize;
        const std::string_view size = what.substr(7);
        const auto x = size.find('x');
        if (x == std::string_view::npos || !parseInt(size.substr(0, x), event.size.x) ||
            !parseInt(size.substr(x + 1), event.size.y) || event.size.x < 1 || event.size.y < 1)
            return bad("resize= needs WxH, both from 1");
        return event;
    }
    if (what == "minimise") return ScriptedEvent{.kind = ScriptedEvent::Kind::Minimise};
    if (what == "unfocus") return ScriptedEvent{.kind = ScriptedEvent::Kind::Unfocus};
    for (;;) {
        if (what.starts_with("Ctrl+") && what.size() > 5) {
            event.mods |= GLFW_MOD_CONTROL, what.remove_prefix(5);
        } else if (what.starts_with("Shift+") && what.size() > 6) {
            event.mods |= GLFW_MOD_SHIFT, what.remove_prefix(6);
        } else {
            break;
        }
    }
    event.key = keyNamed(what);
    if (event.key == 0) return bad("unknown key");
    return event;
}

Status parseEntry(std::string_view entry, std::vector<ScriptedEvent>& out) {
    const auto bad = [entry](std::string_view why) {
        return Error{fmt::format("DIMPLE_TEST_EVENTS: '{}': {}", entry, why)};
    };
    const auto at = entry.rfind('@');
    if (at == std::string_view::npos) return bad("expected EVENT@FRAME");
    auto event = parseWhat(entry.substr(0, at), bad);
    if (!event) return event.error();
    const std::string_view frames = entry.substr(at + 1);
    const auto dash = frames.find('-');
    int first = 0, last = 0;
    if (!parseInt(frames.substr(0, dash), first) ||
        !parseInt(dash == std::string_view::npos ? frames.substr(0, dash) : frames.substr(dash + 1), last) ||
        first < 1 || last < first)
        return bad("the frame is not a number from 1, or a range A-B of them");
    if (last - first >= kMaxRange) return bad(fmt::format("a range spans at most {} frames", kMaxRange));
    for (int f = first;; ++f) {
        out.push_back(*event);
        out.back().frame = f;
        if (f == last) break; // not f <= last: last may be INT_MAX
    }
    return Ok{};
}

} // namespace

Result<std::vector<ScriptedEvent>> parseTestEvents(std::string_view text) {
    std::vector<ScriptedEvent> events;
    while (!text.empty()) {
        const auto comma = text.find(',');
        if (auto parsed = parseEntry(text.substr(0, comma), events); !parsed) return parsed.error();
        text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    }
    return events;
}

void addScriptedInput(const std::vector<ScriptedEvent>& events, int frame, InputState& input) {
    for (const ScriptedEvent& e : events) {
        if (e.frame != frame) continue;
        switch (e.kind) {
        case ScriptedEvent::Kind::Key: input.events.push_back(KeyEvent{e.key, e.mods, true}); break;
        case ScriptedEvent::Kind::Drop: input.droppedPaths.push_back(e.droppedPath); break;
        case ScriptedEvent::Kind::Minimise: input.framebufferSize = {0, 0}; break;
        case ScriptedEvent::Kind::Unfocus: input.focusLost = true; break;
        case ScriptedEvent::Kind::Resize: break;
        }
    }
}

std::optional<glm::ivec2> scriptedResize(const std::vector<ScriptedEvent>& events, int frame) {
    std::optional<glm::ivec2> size;
    for (const ScriptedEvent& e : events)
        if (e.frame == frame && e.kind == ScriptedEvent::Kind::Resize) size = e.size;
    return size;
}

} // namespace dimple::app
