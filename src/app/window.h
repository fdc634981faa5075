#pragma once
// A GLFW window with a GL 4.5 core context. Input arrives as events the
// application turns into commands; the window itself decides nothing.

#include "app/key_bindings.h"
#include "core/result.h"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

struct GLFWwindow;

namespace dimple::app {

// Keys and mouse buttons, queued by GLFW's callbacks in the order they came:
// a press and its release within one frame are both seen, so the press
// counts. The button's state at the poll would miss it.
using InputEvent = std::variant<KeyEvent, ButtonEvent>;

struct InputState {
    std::vector<InputEvent> events; // since the last poll
    std::vector<std::string> droppedPaths;
    glm::vec2 mouseDelta{0.0f};
    bool focusLost = false;        // since the last poll
    glm::ivec2 framebufferSize{0}; // at the poll; 0x0 while minimised
};

// Where the window opens, in screen coordinates. What settings.json
// remembers is kept on the monitor: it may be from a larger screen, or
// another monitor's place.
struct WindowPlacement {
    glm::ivec2 size{1280, 720};
    bool sizeRemembered = false;        // then no larger than the monitor's work area
    std::optional<glm::ivec2> position; // remembered: kept inside that work area
};

// A monitor's area less its panels and docks, in screen coordinates.
struct WorkArea {
    glm::ivec2 origin{0};
    glm::ivec2 size{0};
};
glm::ivec2 fitSize(glm::ivec2 size, const WorkArea& area);
// As near `position` as keeps a window of `size` inside the area; the top
// left corner where the window is larger.
glm::ivec2 fitPosition(glm::ivec2 position, glm::ivec2 size, const WorkArea& area);

class Window {
public:
    static Result<std::unique_ptr<Window>> open(const WindowPlacement& placement, const std::string& title,
                                                bool debugContext);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    bool shouldClose() const;
    void requestClose();
    void cancelClose();
    void setTitle(const std::string& title);
    void setSwapInterval(int interval);
    void swap();
    // Drains events gathered since the last call.
    InputState poll();
    bool keyDown(int key) const;

    glm::ivec2 framebufferSize() const;
    // In screen coordinates, for remembering where the window was.
    glm::ivec2 size() const;
    glm::ivec2 position() const;
    void setSize(glm::ivec2 size);
    // Whether the window's size is another than it opened at: the person
    // resized it (or a test did, for them).
    bool resized() const { return size() != openedSize_; }
    void setCursorCaptured(bool captured);
    bool cursorCaptured() const { return captured_; }
    // The next cursor position starts afresh instead of moving from the last.
    void forgetCursor() { haveCursor_ = false; }
    GLFWwindow* handle() const { return window_; }

private:
    Window() = default;
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void onCursor(GLFWwindow* w, double x, double y);
    static void onButton(GLFWwindow* w, int button, int action, int mods);
    static void onDrop(GLFWwindow* w, int count, const char** paths);
    static void onFocus(GLFWwindow* w, int focused);

    GLFWwindow* window_ = nullptr;
    glm::ivec2 openedSize_{0};
    InputState pending_;
    bool captured_ = false;
    bool haveCursor_ = false;
    glm::dvec2 lastCursor_{0.0};
};

} // namespace dimple::app
