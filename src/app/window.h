#pragma once
// A GLFW window with a GL 4.5 core context. Input arrives as events the
// application turns into commands; the window itself decides nothing.

#include "app/key_bindings.h"
#include "core/result.h"

#include <glm/glm.hpp>

#include <memory>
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

class Window {
public:
    static Result<std::unique_ptr<Window>> open(glm::ivec2 size, const std::string& title, bool debugContext);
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
    void setPosition(glm::ivec2 position);
    void setSize(glm::ivec2 size);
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
    InputState pending_;
    bool captured_ = false;
    bool haveCursor_ = false;
    glm::dvec2 lastCursor_{0.0};
};

} // namespace dimple::app
