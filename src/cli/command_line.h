#pragma once
// The command line as values. Parsing never exits or prints: a usage error
// comes back as an Error, --help as its text, so the fuzzer and the tests
// drive exactly what `dimple` runs.

#include "app/screenshot.h"
#include "app/session.h"
#include "core/result.h"
#include "sim/crater.h"
#include "sim/projectiles.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace dimple::cli {

using app::SceneOptions;

struct CraterOptions {
    std::vector<glm::vec3> directions; // --crater, from the ball's centre
    float radius = kDefaultCraterRadiusM;
    float depth = kDefaultCraterDepthM;
    std::vector<glm::vec3> shootAt;                  // --shoot-at, world points
    float gravity = kStandardGravity;                // --gravity, along -Y
    float projectileSpeed = kDefaultProjectileSpeed; // --projectile-speed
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

// render's anti-aliasing when --samples is left out (the README's
// Anti-aliasing says what it costs).
inline constexpr int kRenderSamples = 4;

struct RenderCommand {
    SceneOptions scene;
    CraterOptions craters;
    std::string outPath;
    int jpegQuality = app::kDefaultJpegQuality; // --quality
    bool jpegQualityGiven = false;              // only a JPEG takes it
    double timeS = 0.0;
    int cubeSize = 0; // 0: auto
    render::MirrorView view = render::MirrorView::Shaded;
    // --frames N given: a sequence or clip, frame k at timeS + k / fps.
    // Without it, one still, as render has always drawn.
    int frames = 1;
    bool framesGiven = false;
    double fps = 30.0;
    int crf = -1;                    // -1: the codec's default
    std::string videoCodec;          // empty: the container's default
    float cameraOrbitDegPerS = 0.0f; // the camera turns about its target's vertical, from time 0
    bool quiet = false;              // no progress line
    int samples = kRenderSamples;    // --samples: supersampling, one of kSampleCounts
    bool operator==(const RenderCommand&) const = default;
};

struct BenchCommand {
    SceneOptions scene;
    int frames = 120;
    int cubeSize = 0; // 0: auto
    bool noBall = false;
    int craters = 0;
    float craterRadius = kDefaultCraterRadiusM;
    int normalMapWidth = 0;    // 0: the scene's map
    float orbitDegPerS = 0.0f; // the camera circles its target: every frame a new view
    // As asked, for the report: "auto" or "faces", which capture alike (one
    // pass per face) since the layered capture was measured and removed.
    std::string capture = "auto";
    int samples = 1; // --samples: supersampling, as render's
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
