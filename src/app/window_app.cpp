#include "app/window_app.h"

#include "app/fly_camera.h"
#include "app/gui.h"
#include "app/gui_panel.h"
#include "app/gun.h"
#include "app/key_bindings.h"
#include "app/screenshot.h"
#include "app/settings.h"
#include "app/test_events.h"
#include "app/window.h"
#include "gl/debug.h"
#include "gl/limits.h"
#include "render/overlay_pass.h"
#include "render/renderer.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <thread>

namespace dimple::app {

namespace {

using Clock = std::chrono::steady_clock;

MoveInput moveInput(const Window& w) {
    MoveInput m;
    auto axis = [&w](int plus, int minus) { return float(w.keyDown(plus)) - float(w.keyDown(minus)); };
    m.axes = {axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q), axis(GLFW_KEY_W, GLFW_KEY_S)};
    m.fast = w.keyDown(GLFW_KEY_LEFT_SHIFT) || w.keyDown(GLFW_KEY_RIGHT_SHIFT);
    return m;
}

// Each +/- press; five presses about triple the radius.
constexpr float kCraterScaleStep = 1.25f;

Clock::duration frameBudget(int fpsCap) {
    if (fpsCap <= 0) return Clock::duration::zero();
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / fpsCap));
}

// Frames per second over half-second windows, for the window's title.
class FpsCounter {
public:
    std::optional<double> tick(Clock::time_point now) {
        ++frames_;
        const double since = std::chrono::duration<double>(now - since_).count();
        if (since < 0.5) return std::nullopt;
        const double rate = frames_ / since;
        since_ = now;
        frames_ = 0;
        return rate;
    }

private:
    Clock::time_point since_ = Clock::now();
    int frames_ = 0;
};

class App {
public:
    App(Window& window, Session session, const WindowSettings& settings, const StoredSettings& stored);

    // Presses the command line's craters; fails naming the one that misses.
    Status start();
    // Returns the exit status.
    int run();
    StoredSettings remembered() const;

private:
    void handleInput(const InputState& input, float dtS);
    void apply(const Command& command);
    void loadNormalMap(const std::string& path);
    void loadScene(const std::string& path);
    void resetEditor(const std::string& mapPath);
    bool keepEdits(const std::string& incoming);
    bool mayClose(int& status);
    void report(const std::string& text, bool error);
    void applyPanelValues();
    void drawGui(const render::FrameStats& stats);
    bool takeScreenshot(const render::RenderTarget& target, bool lastFrame);

    Window& window_;
    Session session_;
    const WindowSettings& settings_;
    StoredSettings stored_;
    render::Renderer renderer_;
    render::OverlayPass overlay_;
    Gui gui_;
    GuiPanel panel_;
    PanelValues values_;
    std::optional<SurfaceEditor> editor_;
    FlyCamera camera_;
    Gun gun_;
    std::vector<ScriptedEvent> script_;
    double simTimeS_ = 0.0;
    bool screenshotRequested_ = false;
    bool closeWarned_ = false;
    int appliedCubeSize_; // 0: auto
};

App::App(Window& window, Session session, const WindowSettings& settings, const StoredSettings& stored)
    : window_(window), session_(std::move(session)), settings_(settings), stored_(stored),
      renderer_({settings.cubeSize}, session_.normalMap), gui_(window.handle()), camera_(initialCamera(session_.scene)),
      gun_(settings.projectiles, settings.shootAt, renderer_.mirrorBvh(), camera_.pose()),
      appliedCubeSize_(settings.cubeSize) {
    values_.reflections = session_.scene.ball.reflections;
    values_.tint = session_.scene.ball.tint;
    values_.autoCubeSize = settings.cubeSize == 0;
    if (settings.cubeSize > 0) values_.fixedCubeSize = settings.cubeSize;
    values_.craterSize = stored.craterSize;
    if (settings.craterRadiusGiven) values_.craterSize.radiusM = settings.craterSize.radiusM;
    if (settings.craterDepthGiven) values_.craterSize.depthM = settings.craterSize.depthM;
    values_.mirrorView = settings.mirrorView;
    values_.projectileSpeed = settings.projectiles.speed;
    values_.gravity = settings.projectiles.gravity;
    panel_.panelOpen = stored.panelOpen;
    window_.setCursorCaptured(!panel_.panelOpen);
    if (!session_.normalMapPath.empty()) stored_.lastNormalMap = session_.normalMapPath;
    panel_.setPaths(stored_.lastNormalMap, stored_.lastScene);
    editor_.emplace(renderer_, editSavePath(settings.saveNormalMapPath, session_.normalMapPath), values_.craterSize);
}

Status App::start() {
    for (const glm::vec3& direction : settings_.craterDirections)
        if (auto pressed = editor_->pressFromCentre(session_.scene, direction); !pressed) return pressed;
    // After the command line's craters: the autosave is the whole map as it
    // was left, those craters included.
    editor_->takeAsStart();
    if (const auto note = editor_->restoreAutosave(kWindowMaxTextureSize)) report(note->text, note->error);
    if (const char* events = std::getenv("DIMPLE_TEST_EVENTS")) {
        auto parsed = parseTestEvents(events);
        if (!parsed) return parsed.error();
        script_ = std::move(parsed).value();
    }
    return Ok{};
}

int App::run() {
    const Clock::duration budget = frameBudget(settings_.fpsCap);
    auto last = Clock::now();
    int frame = 0;
    int status = 0;
    FpsCounter fps;
    while (!window_.shouldClose() || !mayClose(status)) {
        const auto frameStart = Clock::now();
        const float dt = std::chrono::duration<float>(frameStart - last).count();
        last = frameStart;
        panel_.recordFrameTime(dt * 1000.0f);
        if (const auto rate = fps.tick(frameStart)) window_.setTitle(fmt::format("dimple - {:.0f} FPS", *rate));
        ++frame;

        if (const auto size = scriptedResize(script_, frame)) window_.setSize(*size);
        InputState input = window_.poll();
        addScriptedInput(script_, frame, input);
        handleInput(input, dt);
        simTimeS_ += dt;
        const std::span<const Object> shots = gun_.update(input.leftButton && window_.cursorCaptured(), camera_.pose(),
                                                          session_.scene, simTimeS_, *editor_);
        editor_->tickAutosave(frameStart);

        const glm::ivec2 size = input.framebufferSize;
        // Minimised: nothing to draw into, and nothing to wait for either.
        if (size.x <= 0 || size.y <= 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            continue;
        }
        // Per-pass times stall the pipeline, so only while someone can read them.
        renderer_.setTiming(panel_.panelOpen ? render::Timing::Finish : render::Timing::Off);
        editor_->setTimed(panel_.panelOpen);
        const render::FrameContext ctx{session_.scene,     simTimeS_,           camera_.pose(), size,
                                       values_.mirrorView, values_.reflections, true,           shots};
        const render::RenderTarget backBuffer{0, size.x, size.y};
        renderer_.render(ctx, backBuffer);
        // A free cursor is for the panel: no crosshair to aim with.
        if (window_.cursorCaptured()) overlay_.drawCrosshair(0, size.x, size.y);
        drawGui(renderer_.lastStats());

        const bool lastFrame = settings_.frames > 0 && frame >= settings_.frames;
        if (!takeScreenshot(backBuffer, lastFrame) && lastFrame) status = 2;
        window_.swap();
        if (lastFrame) window_.requestClose();
        if (budget > Clock::duration::zero()) std::this_thread::sleep_until(frameStart + budget);
    }
    return status;
}

void App::handleInput(const InputState& input, float dtS) {
    // While a text field has the keyboard, letters are typing, not commands.
    const bool typing = !window_.cursorCaptured() && gui_.typing();
    // Whatever the cursor did while another window had the focus, the jump
    // to where it is on return is not a turn of the camera.
    if (input.focusLost) window_.forgetCursor();
    for (const KeyEvent& key : input.keys) {
        if (typing) continue;
        if (const auto action = actionForKey(key)) apply({*action});
    }
    if (input.rightButtonPressed) apply({Action::ToggleCursor});
    for (const std::string& path : input.droppedPaths) apply({Action::LoadDropped, path});
    if (window_.cursorCaptured()) camera_.turn(input.mouseDelta.x, input.mouseDelta.y);
    if (!typing) camera_.move(moveInput(window_), dtS);
}

void App::apply(const Command& command) {
    switch (command.action) {
    case Action::Quit: window_.requestClose(); break;
    case Action::Screenshot: screenshotRequested_ = true; break;
    case Action::ToggleNormals:
        values_.mirrorView =
            values_.mirrorView == render::MirrorView::Shaded ? render::MirrorView::Normals : render::MirrorView::Shaded;
        break;
    case Action::ToggleReflections:
        values_.reflections =
            values_.reflections == ReflectionMode::Centre ? ReflectionMode::Corrected : ReflectionMode::Centre;
        break;
    case Action::TogglePanel:
        panel_.panelOpen = !panel_.panelOpen;
        // The panel is for the mouse: opening it frees the cursor, closing it recaptures.
        window_.setCursorCaptured(!panel_.panelOpen);
        break;
    case Action::ToggleHelp: panel_.helpOpen = !panel_.helpOpen; break;
    case Action::ToggleCursor: window_.setCursorCaptured(!window_.cursorCaptured()); break;
    case Action::Crater: editor_->pressAtCrosshair(session_.scene, camera_.pose()); break;
    case Action::GrowCrater:
    case Action::ShrinkCrater:
        editor_->scaleCrater(command.action == Action::GrowCrater ? kCraterScaleStep : 1.0f / kCraterScaleStep);
        values_.craterSize = editor_->craterSize();
        report(fmt::format("crater radius {:.3f} m, depth {:.3f} m", values_.craterSize.radiusM,
                           values_.craterSize.depthM),
               false);
        break;
    case Action::Undo: editor_->undo(); break;
    case Action::Redo: editor_->redo(); break;
    case Action::Reset: editor_->reset(); break;
    case Action::Save:
        if (auto saved = editor_->save(); !saved)
            panel_.note(saved.error().message, true, simTimeS_);
        else
            panel_.note("saved the normal map to " + editor_->savePath(), false, simTimeS_);
        break;
    case Action::SaveAs:
        if (auto saved = editor_->saveAs(command.path); !saved)
            panel_.note(saved.error().message, true, simTimeS_);
        else
            panel_.note("saved the normal map to " + command.path, false, simTimeS_);
        break;
    case Action::LoadNormalMap: loadNormalMap(command.path); break;
    case Action::LoadScene: loadScene(command.path); break;
    case Action::LoadDropped:
        if (command.path.ends_with(".png"))
            loadNormalMap(command.path);
        else if (command.path.ends_with(".json"))
            loadScene(command.path);
        else
            report(command.path + ": drop a .png normal map or a .json scene", true);
        break;
    }
}

void App::loadNormalMap(const std::string& path) {
    auto map = dimple::loadNormalMap(path, kWindowMaxTextureSize);
    if (!map) return report(map.error().message, true);
    if (!keepEdits(path)) return;
    renderer_.normalMap().upload(*map);
    resetEditor(path);
    report("loaded the normal map " + path, false);
}

void App::loadScene(const std::string& path) {
    SceneOptions options;
    options.scenePath = path;
    auto loaded = loadSession(options, kWindowMaxTextureSize);
    if (!loaded) return report(loaded.error().message, true);
    if (!keepEdits(path)) return;
    session_ = std::move(loaded).value();
    renderer_.normalMap().upload(session_.normalMap);
    resetEditor(session_.normalMapPath);
    camera_ = FlyCamera(initialCamera(session_.scene));
    values_.reflections = session_.scene.ball.reflections;
    values_.tint = session_.scene.ball.tint;
    // Shots resting on the old scene's objects would point at the wrong ones.
    gun_.setSettings(gun_.settings());
    renderer_.invalidateCapture();
    stored_.lastScene = path;
    report("loaded the scene " + path, false);
}

// A new map starts a new history: the old steps hold texels of the old map.
void App::resetEditor(const std::string& mapPath) {
    editor_.emplace(renderer_, editSavePath(settings_.saveNormalMapPath, mapPath), values_.craterSize);
    if (!mapPath.empty()) stored_.lastNormalMap = mapPath;
    panel_.setPaths(stored_.lastNormalMap, stored_.lastScene);
    if (const auto note = editor_->restoreAutosave(kWindowMaxTextureSize)) report(note->text, note->error);
}

// Before another map replaces this one: its unsaved edits go to its
// autosave, or the new file is not loaded.
bool App::keepEdits(const std::string& incoming) {
    const auto kept = editor_->keepUnsaved();
    if (!kept) {
        report(fmt::format("{}: not loaded, so that the unsaved edits are not lost: {}; save them first", incoming,
                           kept.error().message),
               true);
        return false;
    }
    if (*kept) report("unsaved edits kept in " + editor_->autosavePath(), false);
    return true;
}

// Closing keeps unsaved edits in the autosave. Where that fails, the first
// close only warns, so the person can save them elsewhere; a second quits.
// A run with --frames has nobody to ask: it quits with status 2.
bool App::mayClose(int& status) {
    const auto kept = editor_->keepUnsaved();
    if (kept) {
        if (*kept) report("unsaved edits kept in " + editor_->autosavePath() + "; the next start restores them", false);
        return true;
    }
    const bool scripted = settings_.frames > 0;
    if (scripted || closeWarned_) {
        report("unsaved edits dropped: " + kept.error().message, true);
        if (scripted) status = 2;
        return true;
    }
    report("unsaved edits cannot be kept: " + kept.error().message +
               "; save them (Ctrl+S, or save as in the panel), or quit again to drop them",
           true);
    closeWarned_ = true;
    window_.cancelClose();
    return false;
}

void App::report(const std::string& text, bool error) {
    if (error)
        std::fprintf(stderr, "dimple: error: %s\n", text.c_str());
    else
        std::printf("%s\n", text.c_str());
    panel_.note(text, error, simTimeS_);
}

void App::applyPanelValues() {
    editor_->setCraterSize(values_.craterSize);
    session_.scene.ball.tint = values_.tint;
    const int cubeSize = values_.autoCubeSize ? 0 : values_.fixedCubeSize;
    if (cubeSize != appliedCubeSize_) renderer_.setCubeSize(appliedCubeSize_ = cubeSize);
    renderer_.setRecaptureEverything(values_.recaptureEverything);
    const ProjectileSettings& shots = gun_.settings();
    if (shots.speed != values_.projectileSpeed || shots.gravity != values_.gravity) {
        ProjectileSettings changed = shots;
        changed.speed = values_.projectileSpeed;
        changed.gravity = values_.gravity;
        gun_.setSettings(changed);
    }
}

void App::drawGui(const render::FrameStats& stats) {
    gui_.beginFrame(!window_.cursorCaptured());
    const std::vector<Command> commands =
        panel_.draw(values_,
                    {stats, editor_->lastCraterMs(), editor_->undoSteps(), editor_->redoSteps(), editor_->savePath(),
                     editor_->unsaved(), editor_->autosavePath()},
                    simTimeS_);
    gui_.endFrame();
    applyPanelValues();
    for (const Command& command : commands) apply(command);
}

// Returns false when a screenshot failed.
bool App::takeScreenshot(const render::RenderTarget& target, bool lastFrame) {
    const bool onExit = lastFrame && !settings_.screenshotPath.empty();
    if (!screenshotRequested_ && !onExit) return true;
    screenshotRequested_ = false;
    const std::string path = onExit ? settings_.screenshotPath : screenshotFileName();
    auto saved = saveScreenshot(path, target);
    if (!saved) {
        report(saved.error().message, true);
        return false;
    }
    std::printf("%s\n", path.c_str());
    panel_.note("saved a screenshot to " + path, false, simTimeS_);
    return true;
}

StoredSettings App::remembered() const {
    StoredSettings s = stored_;
    s.panelOpen = panel_.panelOpen;
    s.craterSize = values_.craterSize;
    s.windowSize = window_.size();
    s.windowPos = window_.position();
    return s;
}

// A usage error: one line, and exit status 2.
int fail(const Error& error) {
    std::fprintf(stderr, "dimple: error: %s\n", error.message.c_str());
    return 2;
}

StoredSettings readStoredSettings(const std::string& path) {
    if (path.empty()) return {};
    auto stored = readSettings(path);
    if (stored) return *stored;
    std::fprintf(stderr, "dimple: warning: %s; using the defaults\n", stored.error().message.c_str());
    return {};
}

} // namespace

int runWindowApp(Session session, const WindowSettings& settings) {
    const std::string settingsPath = settingsFilePath();
    const StoredSettings stored = readStoredSettings(settingsPath);
    const glm::ivec2 size = settings.sizeGiven || !stored.windowSize ? settings.size : *stored.windowSize;
    auto opened = Window::open(size, "dimple", true);
    if (!opened) return fail(opened.error());
    Window& window = **opened;
    // As render checks it, now that there is a context to ask.
    if (auto ok = gl::checkCubeSize(settings.cubeSize, gl::queryLimits()); !ok) return fail(ok.error());
    if (stored.windowPos) window.setPosition(*stored.windowPos);
    gl::installDebugOutput();
    // The cap paces frames itself; vsync would fight it.
    window.setSwapInterval(0);

    App app(window, std::move(session), settings, stored);
    if (auto started = app.start(); !started) return fail(started.error());
    const int status = app.run();
    if (settingsPath.empty()) return status;
    if (auto saved = writeSettings(settingsPath, app.remembered()); !saved)
        std::fprintf(stderr, "dimple: warning: %s\n", saved.error().message.c_str());
    return status;
}

} // namespace dimple::app
