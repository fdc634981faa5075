#include "app/screenshot.h"
#include "app/window_app.h"
#include "cli/headless.h"
#include "cli/output_path.h"

#include <cstdio>
#include <cstdlib>

namespace dimple::cli {

namespace {
bool haveDisplay() {
    const char* x = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wayland && *wayland);
}
} // namespace

int runWindow(const WindowCommand& command) {
    if (!haveDisplay()) {
        // No display to open a window on: show what the window would, as a file.
        RenderCommand render;
        render.scene = command.scene;
        render.craters = command.craters;
        render.outPath = command.screenshotPath.empty() ? "dimple-demo.png" : command.screenshotPath;
        render.cubeSize = command.cubeSize;
        render.view = command.view;
        const int status = runRender(render);
        if (status == 0) std::printf("no display: rendered the scene headless to %s\n", render.outPath.c_str());
        return status;
    }
    // Ctrl+S and the autosave beside it write here: a directory that is not
    // there would only surface as a failed save after the dents were made.
    for (const std::string& out : {command.screenshotPath, command.craters.saveNormalMapPath})
        if (!out.empty())
            if (auto ok = checkOutputPath(out); !ok) return fail(ok.error());
    // Limits need a context; the window's own is checked when it opens.
    auto session = app::loadSession(command.scene, app::kWindowMaxTextureSize);
    if (!session) return fail(session.error());
    app::WindowSettings settings;
    settings.size = command.scene.size;
    settings.sizeGiven = command.sizeGiven;
    settings.craterRadiusGiven = command.craterRadiusGiven;
    settings.craterDepthGiven = command.craterDepthGiven;
    settings.mirrorView = command.view;
    settings.fpsCap = command.fpsCap;
    settings.frames = command.frames;
    settings.screenshotPath = command.screenshotPath;
    settings.cubeSize = command.cubeSize;
    settings.craterDirections = command.craters.directions;
    settings.craterSize = {command.craters.radius, command.craters.depth};
    settings.saveNormalMapPath = command.craters.saveNormalMapPath;
    settings.projectiles.speed = command.craters.projectileSpeed;
    settings.projectiles.gravity = command.craters.gravity;
    settings.shootAt = command.craters.shootAt;
    return app::runWindowApp(std::move(session).value(), settings);
}

} // namespace dimple::cli
