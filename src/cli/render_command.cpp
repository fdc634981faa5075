#include "app/gun.h"
#include "app/screenshot.h"
#include "app/session.h"
#include "app/surface_editor.h"
#include "cli/frame_output.h"
#include "cli/headless.h"
#include "cli/interrupt.h"
#include "cli/output_path.h"
#include "cli/progress.h"
#include "gl/debug.h"
#include "gl/egl_context.h"
#include "gl/limits.h"
#include "render/renderer.h"
#include "render/supersampler.h"
#include "render/surface_edits.h"
#include "scene/mirror_export.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <unistd.h>

namespace dimple::cli {

using app::initialCamera;
using app::loadSession;
using app::orbited;

namespace {

// Neither file need exist yet: the paths are compared as the OS would resolve them.
bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ea, eb;
    const auto pa = std::filesystem::weakly_canonical(std::filesystem::absolute(a), ea);
    const auto pb = std::filesystem::weakly_canonical(std::filesystem::absolute(b), eb);
    return !ea && !eb && pa == pb;
}

// One frame of `render`, a still's or a clip's: what to draw in, its pixels
// (RGBA8, top row first) out, supersampled as --samples says.
std::vector<std::uint8_t> renderFrame(render::Supersampler& supersampler, render::Renderer& renderer,
                                      const render::FrameContext& frame, const render::RenderTarget& target) {
    supersampler.render(renderer, frame, target);
    return render::readPixels(target);
}

// The progress line is for a person watching a clip render.
bool showProgress(const RenderCommand& command) {
    return command.framesGiven && command.frames > 1 && !command.quiet && ::isatty(STDERR_FILENO);
}

// Ctrl+C: the frames done are kept, and the status says the run was cut short, as a shell's 128 + SIGINT.
constexpr int kInterruptedStatus = 130;

Status checkMapOutput(const RenderCommand& command) {
    const std::string& mapOut = command.craters.saveNormalMapPath;
    if (mapOut.empty()) return Ok{};
    if (auto writable = checkNormalMapOutput(mapOut); !writable) return writable;
    if (sameFile(mapOut, command.outPath))
        return Error{"--out and --save-normal-map both name " + mapOut + ": one would overwrite the other"};
    return Ok{};
}

// --camera-orbit's turn at a frame's time; unturned, the still's camera is exactly the scene's.
render::CameraPose cameraAt(const RenderCommand& command, const Scene& scene, double timeS) {
    const render::CameraPose start = initialCamera(scene);
    if (command.cameraOrbitDegPerS == 0.0f) return start;
    return orbited(start, scene.camera.target, float(timeS) * command.cameraOrbitDegPerS);
}

} // namespace

Result<Headless> startHeadless(const SceneOptions& scene, int cubeSize) {
    auto context = gl::EglContext::create(false);
    if (!context) return context.error();
    gl::installDebugOutput();
    const gl::Limits limits = gl::queryLimits();
    if (auto ok = gl::checkFrameSize(scene.size, limits); !ok) return ok.error();
    if (auto ok = gl::checkCubeSize(cubeSize, limits); !ok) return ok.error();
    const auto start = std::chrono::steady_clock::now();
    auto session = loadSession(scene, limits.maxTextureSize);
    if (!session) return session.error();
    const double loadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    for (const std::string& warning : app::sessionWarnings(*session))
        std::fprintf(stderr, "dimple: warning: %s\n", warning.c_str());
    return Headless{std::move(context).value(), std::move(session).value(), loadMs};
}

int fail(const Error& error) {
    std::fprintf(stderr, "dimple: error: %s\n", error.message.c_str());
    return 2;
}

int runRender(const RenderCommand& command) {
    auto output = chooseFrameOutput(command);
    if (!output) return fail(output.error());
    if (auto map = checkMapOutput(command); !map) return fail(map.error());
    const std::string& gltfOut = command.craters.saveGltfPath;
    if (!gltfOut.empty()) {
        if (auto writable = checkMirrorGltfOutput(gltfOut); !writable) return fail(writable.error());
        const std::string& mapOut = command.craters.saveNormalMapPath;
        if (sameFile(gltfOut, command.outPath) || (!mapOut.empty() && sameFile(gltfOut, mapOut)))
            return fail(Error{"--save-gltf " + gltfOut + " names a file another output writes"});
    }
    auto headless = startHeadless(command.scene, command.cubeSize);
    if (!headless) return fail(headless.error());
    const Scene& scene = headless->session.scene;

    render::Renderer renderer({command.cubeSize}, headless->session.normalMap, scene.mirrors[0]);
    // The window's edits, without the history nobody here could use.
    render::SurfaceEdits edits(renderer, render::History::None);
    const CraterOptions& craters = command.craters;
    const app::CraterSize craterSize{craters.radius, craters.depth};
    if (auto pressed = app::pressCraters(edits, renderer, scene, craters.directions, craterSize); !pressed)
        return fail(pressed.error());
    // --shoot-at: fired together at time 0 from the camera, by the window's
    // gun, so that a clip's frame is the still `--time` gives for its time.
    // What has landed on the mirror by a frame's time dents it; what is
    // still flying or resting is drawn.
    app::Gun gun({.speed = craters.projectileSpeed, .gravity = craters.gravity}, renderer);
    if (auto fired = gun.fireVolley(scene.camera.position, craters.shootAt); !fired) return fail(fired.error());

    render::OffscreenTarget target(command.scene.size.x, command.scene.size.y);
    // One for the whole clip: its targets are made once.
    render::Supersampler supersampler(command.samples);
    Progress progress(command.frames, showProgress(command));
    // A still is one frame, which Ctrl+C ends at once, as it always has.
    std::optional<InterruptCatcher> interrupt;
    if (command.framesGiven) interrupt.emplace();
    int done = 0;
    for (; done < command.frames && !(interrupt && interrupt->requested()); ++done) {
        const double timeS = command.timeS + done / command.fps;
        const render::CameraPose camera = cameraAt(command, scene, timeS);
        const app::Gun::Frame shots = gun.update(camera, scene, timeS, craterSize);
        for (const EditCommand& press : shots.presses) edits.apply(press);
        const render::FrameContext frame{
            scene, timeS,       camera,   command.scene.size, command.view, scene.mirrors[0].reflections,
            true,  shots.shots, shots.ids};
        if (auto added = (*output)->add(renderFrame(supersampler, renderer, frame, target.target()), done); !added) {
            progress.end(); // the error starts a line of its own
            return fail(added.error());
        }
        progress.frameDone(done + 1);
    }
    progress.end();
    const std::string& mapOut = command.craters.saveNormalMapPath;
    std::vector<std::uint8_t> mapBytes;
    if (!mapOut.empty()) {
        auto encoded = encodeNormalMap(mapOut, renderer.normalMap(0).download());
        if (!encoded) return fail(encoded.error());
        mapBytes = std::move(encoded).value();
    }
    if (auto finished = (*output)->finish(mapOut, mapBytes); !finished) return fail(finished.error());
    // The mirror as the last frame left it, dents and all, even when Ctrl+C cut the clip short.
    if (!gltfOut.empty())
        if (auto saved = saveMirrorGlb(gltfOut, renderer.mirrorBvh(0).mesh(), mirrorModel(scene.mirrors[0]),
                                       renderer.normalMap(0).download());
            !saved)
            return fail(saved.error());
    if (done == command.frames) return 0;
    const std::string kept = (*output)->kept(done);
    std::fprintf(stderr, "dimple: interrupted after %d of %d frames: %s\n", done, command.frames,
                 kept.empty() ? "nothing was written" : kept.c_str());
    return kInterruptedStatus;
}

} // namespace dimple::cli
