#include "app/gun.h"
#include "app/screenshot.h"
#include "app/session.h"
#include "app/surface_editor.h"
#include "cli/headless.h"
#include "cli/output_path.h"
#include "gl/debug.h"
#include "gl/egl_context.h"
#include "gl/limits.h"
#include "render/renderer.h"
#include "render/surface_edits.h"
#include "scene/mirror_export.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace dimple::cli {

using app::initialCamera;
using app::loadSession;

namespace {

// --shoot-at: fired together at time 0 from the camera, by the window's
// gun. What has landed on the mirror by --time dents it; what is still
// flying or resting is drawn.
Result<std::vector<Object>> shoot(render::SurfaceEdits& edits, const render::Renderer& renderer, const Scene& scene,
                                  const RenderCommand& command) {
    const CraterOptions& o = command.craters;
    app::Gun gun({.speed = o.projectileSpeed, .gravity = o.gravity}, renderer);
    if (auto fired = gun.fireVolley(scene.camera.position, o.shootAt); !fired) return fired.error();
    const app::Gun::Frame frame = gun.update(initialCamera(scene), scene, command.timeS, {o.radius, o.depth});
    for (const EditCommand& press : frame.presses) edits.apply(press);
    return std::vector<Object>(frame.shots.begin(), frame.shots.end());
}

// Neither file need exist yet: the paths are compared as the OS would resolve them.
bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ea, eb;
    const auto pa = std::filesystem::weakly_canonical(std::filesystem::absolute(a), ea);
    const auto pb = std::filesystem::weakly_canonical(std::filesystem::absolute(b), eb);
    return !ea && !eb && pa == pb;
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
    const auto out =
        checkPictureOutput(command.outPath, {"--out", true, command.jpegQualityGiven ? command.jpegQuality : 0});
    if (!out) return fail(out.error());
    const std::string& mapOut = command.craters.saveNormalMapPath;
    if (!mapOut.empty()) {
        if (auto writable = checkNormalMapOutput(mapOut); !writable) return fail(writable.error());
        if (sameFile(mapOut, command.outPath))
            return fail(Error{"--out and --save-normal-map both name " + mapOut + ": one would overwrite the other"});
    }
    const std::string& gltfOut = command.craters.saveGltfPath;
    if (!gltfOut.empty()) {
        if (auto writable = checkMirrorGltfOutput(gltfOut); !writable) return fail(writable.error());
        if (sameFile(gltfOut, command.outPath) || (!mapOut.empty() && sameFile(gltfOut, mapOut)))
            return fail(Error{"--save-gltf " + gltfOut + " names a file another output writes"});
    }
    auto headless = startHeadless(command.scene, command.cubeSize);
    if (!headless) return fail(headless.error());
    app::Session& session = headless->session;

    render::Renderer renderer({command.cubeSize}, session.normalMap, session.scene.mirrors[0]);
    // The window's edits, without the history nobody here could use.
    render::SurfaceEdits edits(renderer, render::History::None);
    const app::CraterSize craterSize{command.craters.radius, command.craters.depth};
    if (auto pressed = app::pressCraters(edits, renderer, session.scene, command.craters.directions, craterSize);
        !pressed)
        return fail(pressed.error());
    const auto projectiles = shoot(edits, renderer, session.scene, command);
    if (!projectiles) return fail(projectiles.error());
    std::vector<std::uint8_t> mapBytes;
    if (!mapOut.empty()) {
        auto encoded = encodeNormalMap(mapOut, renderer.normalMap(0).download());
        if (!encoded) return fail(encoded.error());
        mapBytes = std::move(encoded).value();
    }
    render::OffscreenTarget target(command.scene.size.x, command.scene.size.y);
    const render::FrameContext frame{session.scene,
                                     command.timeS,
                                     initialCamera(session.scene),
                                     command.scene.size,
                                     command.view,
                                     session.scene.mirrors[0].reflections,
                                     true,
                                     *projectiles};
    renderer.render(frame, target.target());
    const auto picture = app::encodeScreenshot(out->name(), target.target(), out->encoding);
    if (!picture) return fail(picture.error());
    if (auto written = writeOutputs(*out, *picture, mapOut, mapBytes); !written) return fail(written.error());
    if (!gltfOut.empty())
        if (auto saved = saveMirrorGlb(gltfOut, renderer.mirrorBvh(0).mesh(), mirrorModel(session.scene.mirrors[0]),
                                       renderer.normalMap(0).download());
            !saved)
            return fail(saved.error());
    return 0;
}

} // namespace dimple::cli
