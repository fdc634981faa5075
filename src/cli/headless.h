#pragma once
// The commands: `render` and `bench` run headless, the bare command opens a window.

#include "cli/command_line.h"
#include "gl/egl_context.h"

#include <memory>

namespace dimple::cli {

// Each returns the process exit status: 0, or 2 after printing one error line.
int runRender(const RenderCommand& command);
int runBench(const BenchCommand& command);
// A window where a display exists; otherwise a headless render to a PNG.
int runWindow(const WindowCommand& command);

// What `render` and `bench` both start from: a headless context, sizes
// checked against what its GL allows, and the session loaded.
struct Headless {
    std::unique_ptr<gl::EglContext> context;
    app::Session session;
    double loadMs = 0.0; // reading the session's scene and the files it names, on a steady clock
};
Result<Headless> startHeadless(const SceneOptions& scene, int cubeSize);

// Prints "dimple: error: MESSAGE" and returns 2.
int fail(const Error& error);

} // namespace dimple::cli
