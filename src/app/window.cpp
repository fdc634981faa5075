#include "app/window.h"

#include "gl/keep_loaded.h"

// Before GLFW, which would otherwise pull in the system GL header.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>
#include <fmt/format.h>

namespace dimple::app {

namespace {
Window* owner(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }
std::string glfwError() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "unknown GLFW error";
}
} // namespace

Result<std::unique_ptr<Window>> Window::open(glm::ivec2 size, const std::string& title, bool debugContext) {
    // The display named is not there (a remote session gone, a mistyped
    // DISPLAY): render draws the same frame without one.
    if (!glfwInit())
        return Error{"cannot open a window: " + glfwError() + "; `dimple render --out FILE.png` needs no display"};
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debugContext ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 0); // the renderer draws into its own targets
    GLFWwindow* handle = glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
    if (!handle) {
        const std::string why = glfwError();
        glfwTerminate();
        return Error{"cannot open an OpenGL 4.5 core window: " + why};
    }
    auto window = std::unique_ptr<Window>(new Window());
    window->window_ = handle;
    glfwSetWindowUserPointer(handle, window.get());
    glfwMakeContextCurrent(handle);
    gl::keepLoadedLibrariesForLeakReports();
    glfwSetKeyCallback(handle, onKey);
    glfwSetCursorPosCallback(handle, onCursor);
    glfwSetMouseButtonCallback(handle, onButton);
    glfwSetDropCallback(handle, onDrop);
    glfwSetWindowFocusCallback(handle, onFocus);
    return window;
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void Window::cancelClose() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }

void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void Window::setSwapInterval(int interval) { glfwSwapInterval(interval); }
void Window::swap() { glfwSwapBuffers(window_); }
bool Window::keyDown(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }

InputState Window::poll() {
    glfwPollEvents();
    pending_.framebufferSize = framebufferSize();
    InputState out = std::move(pending_);
    pending_ = {};
    return out;
}

glm::ivec2 Window::framebufferSize() const {
    glm::ivec2 size;
    glfwGetFramebufferSize(window_, &size.x, &size.y);
    return size;
}

glm::ivec2 Window::size() const {
    glm::ivec2 size;
    glfwGetWindowSize(window_, &size.x, &size.y);
    return size;
}

glm::ivec2 Window::position() const {
    glm::ivec2 at;
    glfwGetWindowPos(window_, &at.x, &at.y);
    return at;
}

void Window::setPosition(glm::ivec2 position) { glfwSetWindowPos(window_, position.x, position.y); }
void Window::setSize(glm::ivec2 size) { glfwSetWindowSize(window_, size.x, size.y); }

void Window::setCursorCaptured(bool captured) {
    captured_ = captured;
    glfwSetInputMode(window_, GLFW_CURSOR, captured ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
    if (captured && glfwRawMouseMotionSupported()) glfwSetInputMode(window_, GLFW_RAW_MOUSE_MOTION, GLFW_TRUE);
    // The jump to the captured cursor's position is not a mouse movement.
    haveCursor_ = false;
}

void Window::onKey(GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_REPEAT) return;
    owner(w)->pending_.events.push_back(KeyEvent{key, mods, action == GLFW_PRESS});
}

void Window::onCursor(GLFWwindow* w, double x, double y) {
    Window* self = owner(w);
    if (self->haveCursor_ && self->captured_)
        self->pending_.mouseDelta += glm::vec2(glm::dvec2(x, y) - self->lastCursor_);
    self->lastCursor_ = {x, y};
    self->haveCursor_ = true;
}

void Window::onButton(GLFWwindow* w, int button, int action, int) {
    owner(w)->pending_.events.push_back(ButtonEvent{button, action == GLFW_PRESS});
}

void Window::onFocus(GLFWwindow* w, int focused) {
    if (!focused) owner(w)->pending_.focusLost = true;
}

void Window::onDrop(GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) owner(w)->pending_.droppedPaths.emplace_back(paths[i]);
}

} // namespace dimple::app
