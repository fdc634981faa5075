#pragma once
// The window's running state: the scene, renderer, editor, camera and gun,
// and what the person's commands do to them. window_app.cpp runs the frame
// loop; window_commands.cpp applies the commands.

#include "app/fly_camera.h"
#include "app/gui.h"
#include "app/gui_panel.h"
#include "app/gun.h"
#include "app/recording.h"
#include "app/settings.h"
#include "app/test_events.h"
#include "app/window.h"
#include "app/window_app.h"
#include "render/overlay_pass.h"
#include "render/renderer.h"
#include "render/supersampler.h"

#include <optional>
#include <vector>

namespace dimple::app {

class WindowApp {
public:
    WindowApp(Window& window, Session session, const WindowSettings& settings, const StoredSettings& stored);

    // Presses the command line's craters; fails naming the one that misses.
    Status start();
    // Returns the exit status.
    int run();
    StoredSettings remembered() const;
    // The mirror as it is now, dented, as a glTF binary (scene/mirror_export.h).
    Status exportMirror(const std::string& path);

private:
    void handleInput(const InputState& input, float dtS);
    void apply(const Command& command);
    void loadNormalMap(const std::string& path);
    void loadScene(const std::string& path);
    void loadWorld(const std::string& path);
    void sceneLoaded(const std::string& path);
    void resetEditor(const std::string& mapPath);
    AutosavePlace autosavePlace(const std::string& origin) const;
    void reportRestore();
    void saveTo(const std::string& path, bool replaceAnswered);
    void askBeforeReplacing(const std::string& path);
    void answered();
    void updateLoadOffer();
    void dealWithAutosave(bool recover);
    bool keepEdits(const std::string& incoming);
    bool mayClose(int& status);
    void report(const std::string& text, bool error);
    // Ctrl+G: only to the file --save-gltf named, so no key replaces a file nobody asked for.
    void exportGltf();
    // A warning about what was loaded (a photo as the normal map, parts of a
    // glTF file ignored): on stderr and on screen, after the note that it loaded.
    void warn(const std::string& text);
    void applyPanelValues();
    void drawGui(const render::FrameStats& stats);
    bool takeScreenshot(const render::RenderTarget& target, bool lastFrame, Action kind);
    void toggleRecording();
    // After the scene is drawn, before anything goes over it.
    void recordFrame(glm::ivec2 framebufferSize);
    // `why` (not empty) says why it stopped without F9.
    void stopRecording(const std::string& why = {});

    Window& window_;
    Session session_;
    const WindowSettings& settings_;
    StoredSettings stored_;
    render::Renderer renderer_;
    render::Supersampler supersampler_;
    render::OverlayPass overlay_;
    Gui gui_;
    GuiPanel panel_;
    PanelValues values_;
    SaveGuard files_;
    std::optional<SurfaceEditor> editor_;
    std::string offeredMap_; // empty: nothing offered
    FlyCamera camera_;
    Gun gun_;
    std::vector<ScriptedEvent> script_;
    double simTimeS_ = 0.0;
    // F12: the scene alone, taken before the crosshair and the GUI are
    // drawn over it; Shift+F12: the window as it looks.
    std::optional<Action> screenshotRequested_;
    std::unique_ptr<WindowRecording> recording_; // null: not recording
    glm::ivec2 framebufferSize_{0};
    bool closeWarned_ = false;
    int appliedCubeSize_; // 0: auto
};

} // namespace dimple::app
