#include "app/window_app.h"

#include "app/key_bindings.h"
#include "app/screenshot.h"
#include "app/window_state.h"
#include "gl/debug.h"
#include "gl/limits.h"
#include "scene/mirror_export.h"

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

} // namespace

WindowApp::WindowApp(Window& window, Session session, const WindowSettings& settings, const StoredSettings& stored)
    : window_(window), session_(std::move(session)), settings_(settings), stored_(stored),
      renderer_({settings.cubeSize}, session_.normalMap, session_.scene.mirrors[0]), gui_(window.handle()),
      camera_(initialCamera(session_.scene)), gun_(settings.projectiles, renderer_),
      appliedCubeSize_(settings.cubeSize) {
    values_.reflections = session_.scene.mirrors[0].reflections;
    values_.tint = session_.scene.mirrors[0].tint;
    values_.autoCubeSize = settings.cubeSize == 0;
    if (settings.cubeSize > 0) values_.fixedCubeSize = settings.cubeSize;
    values_.craterSize = stored.craterSize;
    values_.samples = stored.samples;
    if (settings.craterRadiusGiven) values_.craterSize.radiusM = settings.craterSize.radiusM;
    if (settings.craterDepthGiven) values_.craterSize.depthM = settings.craterSize.depthM;
    values_.mirrorView = settings.mirrorView;
    values_.projectileSpeed = settings.projectiles.speed;
    values_.gravity = settings.projectiles.gravity;
    panel_.panelOpen = stored.panelOpen;
    window_.setCursorCaptured(!panel_.panelOpen);
    if (!session_.normalMapPath.empty()) stored_.lastNormalMap = session_.normalMapPath;
    panel_.setPaths(stored_.lastNormalMap, stored_.lastScene);
    files_.loaded(session_.normalMapPath);
    editor_.emplace(renderer_, editSavePath(settings.saveNormalMapPath, session_.normalMapPath), values_.craterSize,
                    autosavePlace(session_.normalMapPath));
}

Status WindowApp::start() {
    if (auto fired = gun_.fireVolley(camera_.pose().position, settings_.shootAt); !fired) return fired;
    if (auto pressed = editor_->pressCraters(session_.scene, settings_.craterDirections); !pressed) return pressed;
    // After the command line's craters: the autosave is the whole map as it
    // was left, those craters included.
    editor_->takeAsStart();
    reportRestore();
    for (const std::string& warning : sessionWarnings(session_)) warn(warning);
    if (const char* events = std::getenv("DIMPLE_TEST_EVENTS")) {
        auto parsed = parseTestEvents(events);
        if (!parsed) return parsed.error();
        script_ = std::move(parsed).value();
    }
    return Ok{};
}

int WindowApp::run() {
    const Clock::duration budget = frameBudget(settings_.fpsCap);
    auto last = Clock::now();
    int frame = 0;
    int status = 0;
    FpsCounter fps;
    while (!window_.shouldClose() || !mayClose(status)) {
        const auto frameStart = Clock::now();
        const float dt = std::chrono::duration<float>(frameStart - last).count();
        last = frameStart;
        panel_.recordFrameTime(dt * 1000.0f, recording_ != nullptr);
        if (const auto rate = fps.tick(frameStart)) window_.setTitle(fmt::format("dimple - {:.0f} FPS", *rate));
        ++frame;

        if (const auto size = scriptedResize(script_, frame)) window_.setSize(*size);
        InputState input = window_.poll();
        addScriptedInput(script_, frame, input);
        framebufferSize_ = input.framebufferSize;
        handleInput(input, dt);
        simTimeS_ += dt;
        const Gun::Frame fired = gun_.update(camera_.pose(), session_.scene, simTimeS_, editor_->craterSize());
        for (const EditCommand& press : fired.presses) editor_->apply(press);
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
        const render::FrameContext ctx{session_.scene,      simTimeS_, camera_.pose(), size,     values_.mirrorView,
                                       values_.reflections, true,      fired.shots,    fired.ids};
        const render::RenderTarget backBuffer{0, size.x, size.y};
        supersampler_.render(renderer_, ctx, backBuffer);
        recordFrame(size);
        const bool lastFrame = settings_.frames > 0 && frame >= settings_.frames;
        bool shot = takeScreenshot(backBuffer, false, Action::Screenshot);
        // A free cursor is for the panel: no crosshair to aim with.
        if (window_.cursorCaptured()) overlay_.drawCrosshair(0, size.x, size.y);
        drawGui(supersampler_.lastStats());

        shot = takeScreenshot(backBuffer, lastFrame, Action::ScreenshotWithOverlays) && shot;
        if (!shot && lastFrame) status = 2;
        window_.swap();
        if (lastFrame) window_.requestClose();
        if (budget > Clock::duration::zero()) std::this_thread::sleep_until(frameStart + budget);
    }
    if (recording_) stopRecording();
    return status;
}

void WindowApp::handleInput(const InputState& input, float dtS) {
    // While a text field has the keyboard, letters are typing, not commands.
    const bool typing = !window_.cursorCaptured() && gui_.typing();
    // Whatever the cursor did while another window had the focus, the jump
    // to where it is on return is not a turn of the camera.
    if (input.focusLost) window_.forgetCursor();
    // A question asked (a save that would replace a file) takes the keys
    // until it is answered.
    const bool asked = panel_.asked().has_value();
    for (const InputEvent& event : input.events) {
        const auto* key = std::get_if<KeyEvent>(&event);
        if (key && typing) continue;
        if (key && asked) {
            if (const auto answer = answerForKey(*key))
                apply({*answer, *answer == Action::SaveAs ? panel_.saveAsAnswer() : std::string()});
            continue;
        }
        if (const auto action = key ? actionForKey(*key) : actionForButton(std::get<ButtonEvent>(event)))
            apply({*action});
    }
    // A free cursor is for the panel: a trigger held as it was freed lets go.
    if (!window_.cursorCaptured()) gun_.release();
    for (const std::string& path : input.droppedPaths) apply({Action::LoadDropped, path});
    if (window_.cursorCaptured()) camera_.turn(input.mouseDelta.x, input.mouseDelta.y);
    if (!typing && !asked) camera_.move(moveInput(window_), dtS);
}

void WindowApp::applyPanelValues() {
    editor_->setCraterSize(values_.craterSize);
    session_.scene.mirrors[0].tint = values_.tint;
    const int cubeSize = values_.autoCubeSize ? 0 : values_.fixedCubeSize;
    if (cubeSize != appliedCubeSize_) renderer_.setCubeSize(appliedCubeSize_ = cubeSize);
    renderer_.setRecaptureEverything(values_.recaptureEverything);
    if (values_.samples != supersampler_.samples()) supersampler_.setSamples(values_.samples);
    const ProjectileSettings& shots = gun_.settings();
    if (shots.speed != values_.projectileSpeed || shots.gravity != values_.gravity) {
        ProjectileSettings changed = shots;
        changed.speed = values_.projectileSpeed;
        changed.gravity = values_.gravity;
        gun_.setSettings(changed);
    }
}

void WindowApp::drawGui(const render::FrameStats& stats) {
    gui_.beginFrame(!window_.cursorCaptured());
    const std::vector<Command> commands =
        panel_.draw(values_,
                    {stats, editor_->lastCraterMs(), editor_->undoSteps(), editor_->redoSteps(), editor_->savePath(),
                     editor_->unsaved(), editor_->autosavePath(), editor_->foreignAutosave(), offeredMap_,
                     camera_.pose().position, camera_.target()},
                    simTimeS_);
    if (recording_) drawRecordingBadge(recording_->elapsedS(simTimeS_), recording_->dropped());
    gui_.endFrame();
    applyPanelValues();
    for (const Command& command : commands) apply(command);
}

// Returns false when a screenshot failed. Called twice a frame: with the
// scene alone, and again over the crosshair and GUI, where --screenshot's
// last frame is taken as the window shows it.
bool WindowApp::takeScreenshot(const render::RenderTarget& target, bool lastFrame, Action kind) {
    const bool onExit = lastFrame && !settings_.screenshotPath.empty();
    if (screenshotRequested_ != kind && !onExit) return true;
    if (screenshotRequested_ == kind) screenshotRequested_.reset();
    const std::string path = onExit ? settings_.screenshotPath : screenshotFileName();
    auto saved = saveScreenshot(path, target, onExit ? settings_.screenshotEncoding : PictureEncoding{});
    if (!saved) {
        report(saved.error().message, true);
        return false;
    }
    std::printf("%s\n", path.c_str());
    panel_.note("saved a screenshot to " + path, false, simTimeS_);
    return true;
}

void WindowApp::toggleRecording() {
    if (recording_) {
        stopRecording();
        return;
    }
    auto started = WindowRecording::start(framebufferSize_, simTimeS_);
    if (!started) {
        report(started.error().message, true);
        return;
    }
    recording_ = std::move(started).value();
    report(fmt::format("recording to {} at {} fps (F9 stops)", recording_->path(), kRecordingFps), false);
}

void WindowApp::recordFrame(glm::ivec2 framebufferSize) {
    if (!recording_) return;
    // The clip's size is fixed from its first frame.
    if (framebufferSize != recording_->windowSize()) return stopRecording("the window changed size");
    if (recording_->failed()) return stopRecording();
    recording_->frameDrawn(0, simTimeS_);
}

void WindowApp::stopRecording(const std::string& why) {
    auto summary = recording_->stop();
    recording_.reset();
    if (!summary) {
        report(summary.error().message, true);
        return;
    }
    const std::string dropped =
        summary->dropped == 0
            ? "none dropped"
            : fmt::format("{} dropped: the encoder fell behind, the frame before held", summary->dropped);
    report(fmt::format("recorded {}: {} frames, {:.2f} s, {}{}", summary->path, summary->frames, summary->seconds,
                       dropped, why.empty() ? "" : "; stopped as " + why),
           false);
}

Status WindowApp::exportMirror(const std::string& path) {
    return saveMirrorGlb(path, renderer_.mirrorBvh(0).mesh(), mirrorModel(session_.scene.mirrors[0]),
                         renderer_.normalMap(0).download());
}

void WindowApp::exportGltf() {
    if (settings_.saveGltfPath.empty())
        return report("export: start dimple with --save-gltf F.glb to name the file", true);
    if (auto exported = exportMirror(settings_.saveGltfPath); !exported) return report(exported.error().message, true);
    report("exported the mirror to " + settings_.saveGltfPath, false);
}

StoredSettings WindowApp::remembered() const {
    StoredSettings s = stored_;
    s.panelOpen = panel_.panelOpen;
    s.craterSize = values_.craterSize;
    s.samples = values_.samples;
    // Only a size the person gave the window: a one-off --size, or a
    // remembered size cut down to this monitor, is not theirs to keep.
    if (window_.resized()) s.windowSize = window_.size();
    s.windowPos = window_.position();
    return s;
}

namespace {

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
    const bool sizeRemembered = !settings.sizeGiven && stored.windowSize;
    auto opened = Window::open({sizeRemembered ? *stored.windowSize : settings.size, sizeRemembered, stored.windowPos},
                               "dimple", true);
    if (!opened) return fail(opened.error());
    Window& window = **opened;
    // As render checks it, now that there is a context to ask.
    if (auto ok = gl::checkCubeSize(settings.cubeSize, gl::queryLimits()); !ok) return fail(ok.error());
    gl::installDebugOutput();
    // The cap paces frames itself; vsync would fight it.
    window.setSwapInterval(0);

    WindowApp app(window, std::move(session), settings, stored);
    if (auto started = app.start(); !started) return fail(started.error());
    int status = app.run();
    if (!settings.saveGltfPath.empty())
        if (auto exported = app.exportMirror(settings.saveGltfPath); !exported) status = fail(exported.error());
    if (settingsPath.empty()) return status;
    if (auto saved = writeSettings(settingsPath, app.remembered()); !saved)
        std::fprintf(stderr, "dimple: warning: %s\n", saved.error().message.c_str());
    return status;
}

} // namespace dimple::app
