#include "cli/gl_limits.h"
#include "cli/headless.h"
#include "app/session.h"
#include "gl/debug.h"
#include "gl/egl_context.h"
#include "render/renderer.h"
#include "app/screenshot.h"

#include <fmt/format.h>

#include <cstdio>

namespace dimple::cli {

using app::initialCamera;
using app::loadSession;

int fail(const Error& error) {
    std::fprintf(stderr, "dimple: error: %s\n", error.message.c_str());
    return 2;
}

int runRender(const RenderCommand& command) {
    if (auto writable = checkOutputPath(command.outPath); !writable) return fail(writable.error());
    auto context = gl::EglContext::create(false);
    if (!context) return fail(context.error());
    gl::installDebugOutput();

    const GlLimits limits = queryGlLimits();
    if (auto ok = checkFrameSize(command.scene.size, limits); !ok) return fail(ok.error());
    if (command.cubeSize > 0)
        if (auto ok = checkCubeSize(command.cubeSize, limits); !ok) return fail(ok.error());
    auto session = loadSession(command.scene, limits.maxTextureSize);
    if (!session) return fail(session.error());

    render::Renderer renderer({command.cubeSize}, session->normalMap);
    render::OffscreenTarget target(command.scene.size.x, command.scene.size.y);
    const render::FrameContext frame{session->scene,
                                     command.timeS,
                                     initialCamera(session->scene),
                                     command.scene.size,
                                     command.view,
                                     session->scene.ball.reflections,
                                     true};
    renderer.render(frame, target.target());
    if (auto saved = app::saveScreenshot(command.outPath, target.target()); !saved) return fail(saved.error());
    return 0;
}

} // namespace dimple::cli
