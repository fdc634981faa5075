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
Result<app::PictureEncoding> screenshotEncoding(const WindowCommand& command) {
    if (command.screenshotPath.empty()) {
        if (command.jpegQualityGiven) return Error{"--quality is for a --screenshot .jpg; F12's screenshots are PNG"};
        return app::PictureEncoding{};
    }
    auto checked = checkPictureOutput(command.screenshotPath,
                                      {"--screenshot", false, command.jpegQualityGiven ? command.jpegQuality : 0});
    if (!checked) return checked.error();
    return checked->encoding;
}

} // namespace

int runWindow(const WindowCommand& command) {
    // The window prints as it goes (screenshots, saves, loads); into a pipe
    // stdout would otherwise hold those lines until the window quits.
    std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
    // Before the headless fallback too, which would take "-" for stdout.
    const auto screenshot = screenshotEncoding(command);
    if (!screenshot) return fail(screenshot.error());
    if (!haveDisplay()) {
        // No display to open a window on: show what the window would, as a file.
        RenderCommand render;
        render.scene = command.scene;
        render.craters = command.craters;
        render.outPath = command.screenshotPath.empty() ? "dimple-demo.png" : command.screenshotPath;
        render.jpegQuality = command.jpegQuality;
        render.jpegQualityGiven = command.jpegQualityGiven;
        render.cubeSize = command.cubeSize;
        render.view = command.view;
        const int status = runRender(render);
        if (status == 0) std::printf("no display: rendered the scene headless to %s\n", render.outPath.c_str());
        return status;
    }
    // Ctrl+S and the autosave beside it write here: a directory that is not
    // there would only surface as a failed save after the dents were made.
    if (const std::string& mapOut = command.craters.saveNormalMapPath; !mapOut.empty())
        if (auto ok = checkNormalMapOutput(mapOut); !ok) return fail(ok.error());
    if (const std::string& gltfOut = command.craters.saveGltfPath; !gltfOut.empty())
        if (auto ok = checkMirrorGltfOutput(gltfOut); !ok) return fail(ok.error());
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
    settings.screenshotEncoding = *screenshot;
    settings.cubeSize = command.cubeSize;
    settings.craterDirections = command.craters.directions;
    settings.craterSize = {command.craters.radius, command.craters.depth};
    settings.saveNormalMapPath = command.craters.saveNormalMapPath;
    settings.saveGltfPath = command.craters.saveGltfPath;
    settings.projectiles.speed = command.craters.projectileSpeed;
    settings.projectiles.gravity = command.craters.gravity;
    settings.shootAt = command.craters.shootAt;
    return app::runWindowApp(std::move(session).value(), settings);
}

} // namespace dimple::cli
