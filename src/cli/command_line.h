#pragma once
// The command line as values. Parsing never exits or prints: a usage error
// comes back as an Error, --help as its text, so the fuzzer and the tests
// drive exactly what `dimple` runs.

#include "app/screenshot.h"
#include "app/session.h"
#include "core/result.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace dimple::cli {

using app::SceneOptions;

struct CraterOptions {
    std::vector<glm::vec3> directions; // --crater, from the ball's centre
    float radius = 0.15f;              // metres
    float depth = 0.04f;               // metres
    std::vector<glm::vec3> shootAt;    // --shoot-at, world points
    float gravity = 9.81f;             // --gravity, m/s^2 along -Y
    float projectileSpeed = 20.0f;     // --projectile-speed, m/s
    std::string saveNormalMapPath;
    std::string saveGltfPath; // --save-gltf: the mirror as a .glb (render: after the frame; window: on exit)
    bool operator==(const CraterOptions&) const = default;
};

struct WindowCommand {
    SceneOptions scene;
    CraterOptions craters;
    int fpsCap = 100; // 0: uncapped
    int frames = 0;   // 0: until closed
    std::string screenshotPath;
    int jpegQuality = app::kDefaultJpegQuality;           // --quality
    int cubeSize = 0;                                     // 0: auto
    render::MirrorView view = render::MirrorView::Shaded; // N toggles it
    // Given on the command line, so they win over the window's stored settings.
    bool sizeGiven = false;
    bool craterRadiusGiven = false;
    bool craterDepthGiven = false;
    bool jpegQualityGiven = false; // only a JPEG takes it
    bool operator==(const WindowCommand&) const = default;
};

struct RenderCommand {
    SceneOptions scene;
    CraterOptions craters;
    std::string outPath;
    int jpegQuality = app::kDefaultJpegQuality; // --quality
    bool jpegQualityGiven = false;              // only a JPEG takes it
    double timeS = 0.0;
    int cubeSize = 0; // 0: auto
    render::MirrorView view = render::MirrorView::Shaded;
    bool operator==(const RenderCommand&) const = default;
};

struct BenchCommand {
    SceneOptions scene;
    int frames = 120;
    int cubeSize = 0; // 0: auto
    bool noBall = false;
    int craters = 0;
    float craterRadius = 0.15f; // metres
    int normalMapWidth = 0;     // 0: the scene's map
    float orbitDegPerS = 0.0f;  // the camera circles its target: every frame a new view
    // As asked, for the report: "auto" or "faces", which capture alike (one
    // pass per face) since the layered capture was measured and removed.
    std::string capture = "auto";
    bool operator==(const BenchCommand&) const = default;
};

// --help and --version: text for stdout, and exit 0.
struct HelpText {
    std::string text;
    bool operator==(const HelpText&) const = default;
};

using Command = std::variant<WindowCommand, RenderCommand, BenchCommand, HelpText>;

// args excludes the program name.
Result<Command> parseCommandLine(const std::vector<std::string>& args);

} // namespace dimple::cli
