#include "app/window_app.h"

#include "app/fly_camera.h"
#include "app/screenshot.h"
#include "app/window.h"
#include "gl/debug.h"
#include "render/overlay_pass.h"
#include "render/renderer.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <span>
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

struct ViewState {
    render::MirrorView mirrorView = render::MirrorView::Shaded;
    ReflectionMode reflections = ReflectionMode::Corrected;
    bool screenshotRequested = false;
};

void applyKey(const KeyEvent& key, Window& window, ViewState& view) {
    if (!key.pressed) return;
    switch (key.key) {
    case GLFW_KEY_ESCAPE: window.requestClose(); break;
    case GLFW_KEY_F12: view.screenshotRequested = true; break;
    case GLFW_KEY_N:
        view.mirrorView =
            view.mirrorView == render::MirrorView::Shaded ? render::MirrorView::Normals : render::MirrorView::Shaded;
        break;
    case GLFW_KEY_C:
        view.reflections =
            view.reflections == ReflectionMode::Centre ? ReflectionMode::Corrected : ReflectionMode::Centre;
        break;
    default: break;
    }
}

// The one place a shot's crater enters the edit history, so it undoes like Space.
void pressShotCrater(SurfaceEditor& editor, CraterSize size, const Impact& impact) {
    CraterLaw law;
    law.radius = size.radiusM;
    law.depth = size.depthM;
    editor.press(craterFromImpact(impact, law));
}

// The left button fires from the camera along the view while the cursor is
// captured, 8 shots a second while held. The shots step with the frame's
// time; what lands dents the mirror.
class Gun {
public:
    Gun(const WindowSettings& settings, const Mesh& mirror, const render::CameraPose& start)
        : projectiles_(settings.projectiles), bvh_(mirror) {
        for (glm::vec3 at : settings.shootAt) projectiles_.fire({start.position, at - start.position}, 0.0);
    }

    std::span<const Object> update(bool held, const render::CameraPose& camera, const Scene& scene, double timeS,
                                   SurfaceEditor& editor) {
        if (trigger_.fires(held, timeS)) projectiles_.fire({camera.position, camera.forward}, timeS);
        impacts_.clear();
        projectiles_.advanceTo(timeS, scene, {bvh_, render::Renderer::mirrorParams(scene).model}, impacts_);
        for (const Impact& impact : impacts_) pressShotCrater(editor, editor.craterSize(), impact);
        drawn_.clear();
        projectiles_.appendObjects(scene, timeS, drawn_);
        return drawn_;
    }

private:
    Projectiles projectiles_;
    Trigger trigger_;
    MeshBvh bvh_;
    std::vector<Impact> impacts_;
    std::vector<Object> drawn_;
};

} // namespace

int runWindowApp(Session session, const WindowSettings& settings) {
    auto opened = Window::open(settings.size, "dimple", true);
    if (!opened) {
        std::fprintf(stderr, "dimple: error: %s\n", opened.error().message.c_str());
        return 2;
    }
    Window& window = **opened;
    gl::installDebugOutput();
    // The cap paces frames itself; vsync would fight it.
    window.setSwapInterval(0);
    window.setCursorCaptured(true);

    render::Renderer renderer({settings.cubeSize}, session.normalMap);
    render::OverlayPass overlay;
    SurfaceEditor editor(renderer, editSavePath(settings.saveNormalMapPath, session.normalMapPath),
                         settings.craterSize);
    for (const glm::vec3& direction : settings.craterDirections) {
        if (auto pressed = editor.pressFromCentre(session.scene, direction); !pressed) {
            std::fprintf(stderr, "dimple: error: %s\n", pressed.error().message.c_str());
            return 2;
        }
    }
    FlyCamera camera(initialCamera(session.scene));
    Gun gun(settings, renderer.mirrorMesh(), camera.pose());
    ViewState view;
    view.reflections = session.scene.ball.reflections;

    const auto frameBudget = settings.fpsCap > 0 ? std::chrono::duration_cast<Clock::duration>(
                                                       std::chrono::duration<double>(1.0 / settings.fpsCap))
                                                 : Clock::duration::zero();
    double simTimeS = 0.0;
    auto last = Clock::now();
    auto titleSince = last;
    int titleFrames = 0;
    int frame = 0;
    int status = 0;
    while (!window.shouldClose()) {
        const auto frameStart = Clock::now();
        const float dt = std::chrono::duration<float>(frameStart - last).count();
        last = frameStart;

        const InputState input = window.poll();
        for (const KeyEvent& key : input.keys)
            if (!editor.applyKey(key, session.scene, camera.pose())) applyKey(key, window, view);
        if (input.rightButtonPressed) window.setCursorCaptured(!window.cursorCaptured());
        if (window.cursorCaptured()) camera.turn(input.mouseDelta.x, input.mouseDelta.y);
        camera.move(moveInput(window), dt);
        simTimeS += dt;
        const std::span<const Object> shots =
            gun.update(input.leftButton && window.cursorCaptured(), camera.pose(), session.scene, simTimeS, editor);

        const glm::ivec2 size = window.framebufferSize();
        // Minimised: nothing to draw into, and nothing to wait for either.
        if (size.x <= 0 || size.y <= 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            continue;
        }
        const render::FrameContext ctx{session.scene, simTimeS,        camera.pose(), size,
                                       view.mirrorView, view.reflections, true, shots};
        const render::RenderTarget backBuffer{0, size.x, size.y};
        renderer.render(ctx, backBuffer);
        if (window.cursorCaptured()) overlay.drawCrosshair(0, size.x, size.y);

        ++frame;
        const bool last_frame = settings.frames > 0 && frame >= settings.frames;
        if (view.screenshotRequested || (last_frame && !settings.screenshotPath.empty())) {
            const std::string path = last_frame && !settings.screenshotPath.empty() ? settings.screenshotPath
                                                                                    : screenshotFileName();
            if (auto saved = saveScreenshot(path, backBuffer); saved)
                std::printf("%s\n", path.c_str());
            else {
                std::fprintf(stderr, "dimple: error: %s\n", saved.error().message.c_str());
                if (last_frame) status = 2;
            }
            view.screenshotRequested = false;
        }
        window.swap();
        if (last_frame) window.requestClose();

        ++titleFrames;
        const double since = std::chrono::duration<double>(Clock::now() - titleSince).count();
        if (since >= 0.5) {
            window.setTitle(fmt::format("dimple - {:.0f} FPS", titleFrames / since));
            titleSince = Clock::now();
            titleFrames = 0;
        }
        if (frameBudget > Clock::duration::zero()) std::this_thread::sleep_until(frameStart + frameBudget);
    }
    return status;
}

} // namespace dimple::app
