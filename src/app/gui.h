#pragma once
// Dear ImGui on the window: its context and its GLFW and OpenGL3 backends.
// The backend draws with GL objects of its own, outside gl::'s wrappers and
// counts, and sets the state it needs, so it goes last in the frame.

struct GLFWwindow;

namespace dimple::app {

class Gui {
public:
    // The window must outlive this. Installs ImGui's GLFW callbacks, which
    // pass every event on to the window's own.
    explicit Gui(GLFWwindow* window);
    ~Gui();
    Gui(const Gui&) = delete;
    Gui& operator=(const Gui&) = delete;

    // ImGui sees the mouse only while the cursor is free; a captured one
    // steers the camera.
    void beginFrame(bool cursorFree);
    // Draws what was built since beginFrame into the bound framebuffer.
    void endFrame();

    // A text field has the keyboard: keys are typing, not commands.
    bool typing() const;
};

} // namespace dimple::app
